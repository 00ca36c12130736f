# The default display: a 24" 16:9 1920x1080 monitor at 600 mm. Size from the diagonal (docs/optics.md):
# W = 25.4·24/sqrt(1 + (9/16)²) = 531.3 mm, H = 298.9 mm, pitch 0.277 mm.
kind: desktop
description: 24-inch 1080p monitor at 600 mm (the default)
resolution: [1920, 1080]
diagonal_in: 24
viewer_distance_mm: 600
ipd_mm: 64
