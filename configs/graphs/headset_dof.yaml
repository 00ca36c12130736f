# The headset graph with depth of field (docs/foveation.md, stereo.md, distortion.md, dof.md): each eye of the Rift CV1 drawn by
# layered foveated rendering on the distortion render target, with its linear view depth; depth of field for a 4 mm
# pupil focused on what the eye looks at (the image centre), reading the color and view depth layers directly, so
# neither is composited (`vrgraph check` says so); then the panel, barrel pre-warped per channel. configs/graphs/headset.yaml renders every pixel and foveates after;
# configs/graphs/headset_layered.yaml is this graph without depth of field.
vrgraph: 1
display: rift_cv1
scene:
  preset: ee267
  backdrop: true
passes:
  - {name: left, type: foveated_raster, out: {dst: left_sharp, view_depth: left_depth},
     params: {eye: left, target: distortion, m: 0.0275}}
  - {name: right, type: foveated_raster, out: {dst: right_sharp, view_depth: right_depth},
     params: {eye: right, target: distortion, m: 0.0275}}
  - {name: left_dof, type: dof, in: {color: left_sharp, depth: left_depth}, out: {dst: left_eye},
     params: {pupil_mm: 4, eye: left, target: distortion}}
  - {name: right_dof, type: dof, in: {color: right_sharp, depth: right_depth}, out: {dst: right_eye},
     params: {pupil_mm: 4, eye: right, target: distortion}}
  - {name: panel, type: distort, in: {left: left_eye, right: right_eye}, out: {dst: panel}, params: {target: distortion}}
outputs: [panel]
