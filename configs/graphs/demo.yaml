# The default demo: a Siemens star and a grid, blurred, with an 8-bit preview. No input file needed.
vrgraph: 1
resources:
  star: {format: rgba16f, size: [1920, 1080]}
passes:
  - name: star
    type: pattern
    out: {dst: star}
    params: {kind: siemens_star, spokes: 48}
  - name: blur
    type: gaussian
    in:  {src: star}
    out: {dst: blurred}
    params: {sigma: 3.0}
  - name: preview
    type: convert
    in:  {src: blurred}
    out: {dst: preview}
    params: {clamp: true}
outputs: [blurred, preview]
