# Google Cardboard v1 (docs/distortion.md): k1 = 0.441, k2 = 0.156, lens-to-panel 42 mm, lenses 60 mm apart.
# ASSUMED (not in docs/distortion.md): the phone panel, a 1920x1080 phone of 121 x 68 mm (about 5.5 inches); the lens
# focal length 45 mm, chosen only so the panel sits inside the focal length (42 < 45); eye relief 18 mm.
kind: headset
description: Google Cardboard v1 with a 1920x1080 phone (panel, focal length and eye relief assumed)
resolution: [1920, 1080]
panel_mm: [121, 68]             # assumed phone
focal_length_mm: 45             # assumed
lens_to_panel_mm: 42
eye_relief_mm: 18               # assumed
ipd_mm: 64
lens_separation_mm: 60
distortion:
  model: polynomial
  coefficients: [0.441, 0.156]
