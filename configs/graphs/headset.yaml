# The headset graph (REFERENCE.md sections 4 and 5): both eyes rendered for the Rift CV1 profile (per-eye frusta
# through the thin-lens magnifier), then the panel image, each eye barrel pre-warped around its lens centre with
# per-channel chromatic-aberration correction.
vrgraph: 1
display: rift_cv1
scene:
  preset: ee267
  backdrop: true
passes:
  - {name: left, type: raster, out: {color: left_eye}, params: {eye: left}}
  - {name: right, type: raster, out: {color: right_eye}, params: {eye: right}}
  - {name: panel, type: distort, in: {left: left_eye, right: right_eye}, out: {dst: panel}}
outputs: [panel]
