# EE267's View-Master VR profile (docs/stereo.md): panel 132.5 x 74.5 mm, 1920x1080, lens focal length 40 mm,
# lens diameter 34 mm, lens-to-panel 39 mm, eye relief 18 mm, IPD 64 mm (lenses IPD apart).
# Distortion (docs/distortion.md): EE267 publishes no k for this viewer; k1 = 0.39, k2 = 0.14 are hand-tuned values.
kind: headset
description: EE267 View-Master VR viewer with a 5.5-inch 1080p phone
resolution: [1920, 1080]
panel_mm: [132.5, 74.5]
focal_length_mm: 40
lens_to_panel_mm: 39
eye_relief_mm: 18
ipd_mm: 64
lens_diameter_mm: 34
distortion:
  model: polynomial
  coefficients: [0.39, 0.14]   # hand-tuned, not published
