# Oculus Rift DK2 (docs/distortion.md, values from OpenHMD): panotools distortion (a, b, c, d) =
# (0.247, -0.145, 0.103, 0.795), chromatic factors (0.985, 1.0, 1.015).
# ASSUMED (commonly documented, not in docs/distortion.md): one 1920x1080 panel of 126 x 71 mm (5.7 inches), lens
# separation 63.5 mm as on the DK1. ASSUMED geometry, as for rift_dk1: eye relief 12 mm, lens-to-panel 29 mm,
# focal length 30 mm.
kind: headset
description: Oculus Rift DK2 (panel as commonly documented; lens geometry assumed)
resolution: [1920, 1080]
panel_mm: [126, 71]             # assumed (commonly documented)
focal_length_mm: 30             # assumed
lens_to_panel_mm: 29            # assumed
eye_relief_mm: 12               # assumed
ipd_mm: 64
lens_separation_mm: 63.5        # assumed, as DK1
distortion:
  model: panotools
  coefficients: [0.247, -0.145, 0.103, 0.795]
  aberration: [0.985, 1.0, 1.015]
