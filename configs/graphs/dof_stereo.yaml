# Depth of field for both eyes, focused where the viewer looks (the depth under the gaze point, the image centre),
# merged into a red-cyan anaglyph.
vrgraph: 1
display: monitor_27in_1080p_800mm
scene:
  preset: ee267
  backdrop: true
passes:
  - {name: left, type: raster, out: {color: left_sharp, depth: left_depth}, params: {eye: left}}
  - {name: right, type: raster, out: {color: right_sharp, depth: right_depth}, params: {eye: right}}
  - {name: left_dof, type: dof, in: {color: left_sharp, depth: left_depth}, out: {dst: left_eye}, params: {eye: left}}
  - {name: right_dof, type: dof, in: {color: right_sharp, depth: right_depth}, out: {dst: right_eye}, params: {eye: right}}
  - {name: merge, type: anaglyph, in: {left: left_eye, right: right_eye}, out: {dst: anaglyph}}
outputs: [anaglyph]
