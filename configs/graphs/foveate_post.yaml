# Foveation as a post-process (EE267 style): a full-resolution render of one eye, then peripheral layers made from
# it (box downsample and blur at each layer's resolution) and composited; the fovea is the render itself.
vrgraph: 1
display: guenter_1080p_590mm
scene:
  preset: ee267
  shading: phong
  backdrop: true
passes:
  - name: render
    type: raster
    out: {color: full}
  - name: fovea
    type: foveate
    in:  {src: full}
    out: {dst: foveated}
    params: {m: 0.0275, layers: 3, kernel: gaussian}
outputs: [foveated]
