# The default demo: EE267's four lit teapots, rendered once per eye with off-axis frusta (parallel axes, no toe-in)
# for a 27" 1080p monitor viewed from 800 mm, merged into a red-cyan anaglyph (view with red-cyan glasses). The
# viewer sits where EE267 puts it, 800 mm from the origin, so the screen plane passes through the middle of the
# scene: the front teapot stands out of the screen, the back ones sink behind it.
vrgraph: 1
display: monitor_27in_1080p_800mm
scene:
  preset: ee267
  shading: phong
passes:
  - name: left
    type: raster
    out: {color: left_eye}
    params: {eye: left}
  - name: right
    type: raster
    out: {color: right_eye}
    params: {eye: right}
  - name: merge
    type: anaglyph
    in:  {left: left_eye, right: right_eye}
    out: {dst: anaglyph}
    params: {method: dubois}
outputs: [anaglyph, left_eye, right_eye]
