# The headset graph (docs/foveation.md, stereo.md, distortion.md): both eyes rendered for the Rift CV1 profile (per-eye frusta
# through the thin-lens magnifier), each widened to the field the lens warp samples at the size that keeps one
# rendered pixel per panel pixel at the lens centre (`target: distortion`, the render target of `vrgraph optics`),
# foveated as a post-process around the centre of each eye's image, then the panel, each eye barrel pre-warped
# around its lens centre with per-channel chromatic-aberration correction.
vrgraph: 1
display: rift_cv1
scene:
  preset: ee267
  backdrop: true
passes:
  - {name: left, type: raster, out: {color: left_sharp}, params: {eye: left, target: distortion}}
  - {name: right, type: raster, out: {color: right_sharp}, params: {eye: right, target: distortion}}
  - {name: left_fovea, type: foveate, in: {src: left_sharp}, out: {dst: left_eye}, params: {m: 0.0275}}
  - {name: right_fovea, type: foveate, in: {src: right_sharp}, out: {dst: right_eye}, params: {m: 0.0275}}
  - {name: panel, type: distort, in: {left: left_eye, right: right_eye}, out: {dst: panel}, params: {target: distortion}}
outputs: [panel]
