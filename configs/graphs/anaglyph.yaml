# The default demo: EE267's four lit teapots, rendered once per eye with off-axis frusta (parallel axes, no toe-in)
# for a 24" 1080p monitor viewed from 600 mm, merged into a red-cyan anaglyph (view with red-cyan glasses).
vrgraph: 1
display: desktop_1080p_600mm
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
