// A dispatch over up to four rectangles of the image at once (passes/foveated_raster/composite.cpp): lavapipe pays
// for each dispatch (docs/platform.md), and a composite step writes up to four parts of a layer's square. The
// workgroups, numbered row by row over the grid, cover the rectangles in turn, each one's in rows of
// ceil(width / group.x); an empty rectangle has none.
//
// lavapipe evaluates this for every invocation, in vectors, where an integer division becomes eight scalar ones:
// the group sizes are powers of two (shifts), and the one true division, by the workgroups in a row, is a float
// reciprocal's product corrected by a step (exact for indices below 2^24).
//
// False for the workgroups past the last rectangle (the grid is rounded up to whole rows); otherwise the workgroup's
// rectangle and the pixel its first invocation covers.
//
// The includer declares AREA_COUNT: 1 when a dispatch covers one rectangle, over a grid of its workgroups, which
// costs no search at all (the fovea's general kernel pays it at every pixel otherwise).
bool area_group(ivec4 areas[4], ivec2 group_log2, out ivec4 area, out ivec2 origin) {
  if (AREA_COUNT == 1) {
    area = areas[0];
    origin = areas[0].xy + (ivec2(gl_WorkGroupID.xy) << group_log2);
    return true;
  }
  int id = int(gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x);
  for (int a = 0; a < 4; ++a) {
    const ivec2 extent = max(areas[a].zw - areas[a].xy, ivec2(0));
    const ivec2 groups = (extent + (ivec2(1) << group_log2) - 1) >> group_log2;
    const int n = groups.x * groups.y;
    if (id < n) {
      int row = int(float(id) * (1.0 / float(groups.x)));
      int col = id - row * groups.x;
      if (col < 0) {
        row -= 1;
        col += groups.x;
      } else if (col >= groups.x) {
        row += 1;
        col -= groups.x;
      }
      area = areas[a];
      origin = areas[a].xy + (ivec2(col, row) << group_log2);
      return true;
    }
    id -= n;
  }
  return false;
}
