# The pre-warp of a calibration grid (docs/distortion.md): a grid pattern per eye through the headset's
# distortion correction, so the warp and the chromatic split can be seen. Override the headset with
# --set display... or use another profile: vrgraph run configs/graphs/grid.yaml (default: Rift DK1).
vrgraph: 1
display: rift_dk1
resources:
  grid: {size: display}
passes:
  - {name: grid, type: pattern, out: {dst: grid}, params: {kind: grid, cell_px: 32, line_px: 2}}
  - {name: panel, type: distort, in: {left: grid, right: grid}, out: {dst: panel}}
outputs: [panel]
