# The headset graph with layered foveated rendering (docs/foveation.md, stereo.md, distortion.md): each eye of the Rift CV1
# drawn by `foveated_raster`, its layers at their own resolutions through their sub-frusta of the distortion render
# target (`target: distortion`), then the panel, barrel pre-warped per channel, its distortion sampling the layers
# directly: nothing else reads the eye images, so they are never composited (`vrgraph check` says so; docs/foveation.md,
# "Reading the layers"). Compare with configs/graphs/headset.yaml, which renders every pixel and foveates as a
# post-process.
vrgraph: 1
display: rift_cv1
scene:
  preset: ee267
  backdrop: true
passes:
  - {name: left, type: foveated_raster, out: {dst: left_eye}, params: {eye: left, target: distortion, m: 0.0275}}
  - {name: right, type: foveated_raster, out: {dst: right_eye}, params: {eye: right, target: distortion, m: 0.0275}}
  - {name: panel, type: distort, in: {left: left_eye, right: right_eye}, out: {dst: panel}, params: {target: distortion}}
outputs: [panel]
