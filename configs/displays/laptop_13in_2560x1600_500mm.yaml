# A 13.3" 16:10 2560x1600 laptop screen at 500 mm. Size from the diagonal (docs/optics.md):
# W = 25.4·13.3/sqrt(1 + (10/16)²) = 286.5 mm, H = 179.0 mm, pitch 0.112 mm.
kind: desktop
description: 13.3-inch 2560x1600 laptop at 500 mm
resolution: [2560, 1600]
diagonal_in: 13.3
viewer_distance_mm: 500
ipd_mm: 64
