// A dispatch over up to four rectangles of the image at once (passes/foveated_raster/composite.cpp): lavapipe pays
// for each dispatch (docs/platform.md), and a composite step writes up to four parts of a layer's square. The
// workgroups, numbered row by row over the grid, cover the rectangles in turn, each one's in rows of
// ceil(width / group.x); an empty rectangle has none.
//
// lavapipe evaluates this for every invocation, in vectors: the host gives each rectangle's first workgroup and
// workgroups per row (`first`: the total in x, then where rectangles 1 to 3 start; an empty one starts where the
// next does, so it is never chosen), which leaves three comparisons and one division by the workgroups in a row,
// a float reciprocal's product corrected by a step (exact for indices below 2^24). The group sizes are powers of
// two.
//
// The includer declares AREA_COUNT: 1 when a dispatch covers one rectangle, over a grid of its workgroups, which
// costs no search at all (the fovea's general kernel pays it at every pixel otherwise).
//
// False for the workgroups past the last rectangle (the grid is rounded up to whole rows); otherwise the workgroup's
// rectangle and the pixel its first invocation covers.
bool area_group(ivec4 areas[4], ivec4 first, ivec4 columns, ivec2 group_log2, out ivec4 area, out ivec2 origin) {
  if (AREA_COUNT == 1) {
    area = areas[0];
    origin = areas[0].xy + (ivec2(gl_WorkGroupID.xy) << group_log2);
    return true;
  }
  const int id = int(gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x);
  if (id >= first.x) return false;
  area = areas[0];
  int start = 0, cols = columns.x;
  if (id >= first.y) {
    area = areas[1];
    start = first.y;
    cols = columns.y;
  }
  if (id >= first.z) {
    area = areas[2];
    start = first.z;
    cols = columns.z;
  }
  if (id >= first.w) {
    area = areas[3];
    start = first.w;
    cols = columns.w;
  }
  const int local = id - start;
  int row = int(float(local) * (1.0 / float(cols)));
  int col = local - row * cols;
  if (col < 0) {
    row -= 1;
    col += cols;
  } else if (col >= cols) {
    row += 1;
    col -= cols;
  }
  origin = area.xy + (ivec2(col, row) << group_log2);
  return true;
}
