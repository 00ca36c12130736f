# Depth of field (docs/dof.md): EE267's teapots for one eye, focused on the teapot at the origin (the
# viewer is 800 mm away), a 4 mm pupil, every pixel of the disc up to 11 px (EE267).
vrgraph: 1
display: monitor_27in_1080p_800mm
scene:
  preset: ee267
  backdrop: true
passes:
  - name: render
    type: raster
    out: {color: sharp, depth: depth}
  - name: dof
    type: dof
    in:  {color: sharp, depth: depth}
    out: {dst: blurred}
    params: {pupil_mm: 4, focus_mm: 800, max_radius_px: 11, samples: disc}
outputs: [blurred]
