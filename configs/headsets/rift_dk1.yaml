# Oculus Rift DK1 (docs/distortion.md, values from OpenHMD): panel 149.76 x 93.6 mm, 1280x800, lens separation
# 63.5 mm, lens centre 46.8 mm from the panel bottom (the panel's middle, as v = 0.5 assumes), eye-to-panel 41 mm.
# Panotools distortion (a, b, c, d) = (1.003, -1.005, 0.403, 0.599), chromatic factors (0.985, 1.0, 1.015).
# ASSUMED (not in docs/distortion.md): eye relief 12 mm, so lens-to-panel = 41 - 12 = 29 mm, and a focal length of 30 mm
# (just beyond the panel, so the virtual image lies far away: d = 870 mm).
kind: headset
description: Oculus Rift DK1 (focal length and eye relief assumed)
resolution: [1280, 800]
panel_mm: [149.76, 93.6]
focal_length_mm: 30             # assumed
lens_to_panel_mm: 29            # 41 mm eye-to-panel minus the assumed eye relief
eye_relief_mm: 12               # assumed
ipd_mm: 64
lens_separation_mm: 63.5
distortion:
  model: panotools
  coefficients: [1.003, -1.005, 0.403, 0.599]
  aberration: [0.985, 1.0, 1.015]
