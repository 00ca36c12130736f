# The headset graph with depth of field (REFERENCE.md sections 4, 5 and 6): both eyes rendered for the Rift CV1
# profile, each blurred by the depth of field of a 4 mm pupil focused on what the eye looks at (the image centre),
# foveated as a post-process, then the panel, barrel pre-warped per channel. configs/graphs/headset.yaml is the same
# graph without depth of field.
vrgraph: 1
display: rift_cv1
scene:
  preset: ee267
  backdrop: true
passes:
  - {name: left, type: raster, out: {color: left_sharp, depth: left_depth}, params: {eye: left, target: distortion}}
  - {name: right, type: raster, out: {color: right_sharp, depth: right_depth}, params: {eye: right, target: distortion}}
  - {name: left_dof, type: dof, in: {color: left_sharp, depth: left_depth}, out: {dst: left_focused},
     params: {pupil_mm: 4, eye: left, target: distortion}}
  - {name: right_dof, type: dof, in: {color: right_sharp, depth: right_depth}, out: {dst: right_focused},
     params: {pupil_mm: 4, eye: right, target: distortion}}
  - {name: left_fovea, type: foveate, in: {src: left_focused}, out: {dst: left_eye}, params: {m: 0.0275}}
  - {name: right_fovea, type: foveate, in: {src: right_focused}, out: {dst: right_eye}, params: {m: 0.0275}}
  - {name: panel, type: distort, in: {left: left_eye, right: right_eye}, out: {dst: panel}, params: {target: distortion}}
outputs: [panel]
