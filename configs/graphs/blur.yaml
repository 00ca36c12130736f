# Blur an input image: vrgraph run configs/graphs/blur.yaml --input frame=in.exr --output blurred=blurred.exr
vrgraph: 1
inputs: [frame]
passes:
  - name: blur
    type: gaussian
    in:  {src: frame}
    out: {dst: blurred}
    params: {sigma: 3.0, radius: 8}
outputs: [blurred]
