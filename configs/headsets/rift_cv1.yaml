# Oculus Rift CV1 (docs/distortion.md, values from OpenHMD): panotools distortion (a, b, c, d) =
# (0.098, 0.324, -0.241, 0.819), chromatic factors (0.9952420, 1.0, 1.0008074).
# ASSUMED (commonly documented, not in docs/distortion.md): two 1080x1200 panels, 2160x1200 in all, modelled as one panel
# of 122.8 x 68.2 mm; the lenses slide to the wearer's IPD (58-72 mm), so they sit IPD apart.
# ASSUMED geometry: eye relief 14 mm, lens-to-panel 38 mm, focal length 40 mm.
kind: headset
description: Oculus Rift CV1 (panel as commonly documented; lens geometry assumed)
resolution: [2160, 1200]
panel_mm: [122.8, 68.2]         # assumed (commonly documented)
focal_length_mm: 40             # assumed
lens_to_panel_mm: 38            # assumed
eye_relief_mm: 14               # assumed
ipd_mm: 64
distortion:
  model: panotools
  coefficients: [0.098, 0.324, -0.241, 0.819]
  aberration: [0.9952420, 1.0, 1.0008074]
