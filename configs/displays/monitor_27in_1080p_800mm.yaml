# A 27" 16:9 1920x1080 monitor viewed from 800 mm. Size from the diagonal (docs/optics.md):
# W = 25.4·27/sqrt(1 + (9/16)²) = 597.7 mm, H = 336.2 mm, pitch 0.311 mm.
kind: desktop
description: 27-inch 1080p monitor at 800 mm
resolution: [1920, 1080]
diagonal_in: 27
viewer_distance_mm: 800
ipd_mm: 64
