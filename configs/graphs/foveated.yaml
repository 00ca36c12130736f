# Foveated rendering per eye (Guenter et al. 2012): three layers whose bounds follow the acuity model, each drawn at
# its own resolution through its own sub-frustum, composited to a full-resolution image per eye. Guenter's desktop:
# a 1920x1080 panel 510 mm wide, viewed from 590 mm; gaze at the image centre.
vrgraph: 1
display: guenter_1080p_590mm
scene:
  preset: ee267
  shading: phong
passes:
  - name: left
    type: foveated_raster
    out: {dst: left_eye}
    params: {eye: left, m: 0.0275, layers: 3}
  - name: right
    type: foveated_raster
    out: {dst: right_eye}
    params: {eye: right, m: 0.0275, layers: 3}
outputs: [left_eye, right_eye]
