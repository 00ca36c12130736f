# A retina-class display per eye (docs/optics.md, human vision): covering 150 x 135 degrees at about 1 arcmin
# per pixel takes about 9000 x 8000 pixels. Modelled as a flat screen 100 mm from the eye spanning that field:
# width 2·100·tan(75°) = 746.4 mm, height 2·100·tan(67.5°) = 482.8 mm (so the pixels are not square: 0.0829 mm
# across, 0.0604 mm down; the planner uses the horizontal pitch). Assumed geometry, for analytic savings at the
# limit of human vision; a flat screen this wide is not a real headset.
kind: desktop
resolution: [9000, 8000]
width_mm: 746.4
height_mm: 482.8
viewer_distance_mm: 100
ipd_mm: 64
