// The GLSL types the inspector can show, each with its base type and number of components (of a
// column, for a matrix): the variable list keeps only variables of these types. A matrix is shown
// one column at a time or applied to a vector (matrixFunction()); samplers and structs have no
// colour of their own and are left out of the list.
export const TYPES = {
  float: ['float', 1],
  vec2: ['float', 2],
  vec3: ['float', 3],
  vec4: ['float', 4],
  int: ['int', 1],
  ivec2: ['int', 2],
  ivec3: ['int', 3],
  ivec4: ['int', 4],
  bool: ['bool', 1],
  bvec2: ['bool', 2],
  bvec3: ['bool', 3],
  bvec4: ['bool', 4],
};
// matCxR has C columns of R rows (GLSL ES 3.00 section 4.1.6); matN is matNxN.
export const MATRICES = {};
for (const c of [2, 3, 4]) {
  for (const r of [2, 3, 4]) MATRICES[`mat${c}x${r}`] = { columns: c, rows: r };
  MATRICES[`mat${c}`] = { columns: c, rows: c };
}
for (const [type, { rows }] of Object.entries(MATRICES)) TYPES[type] = ['float', rows];
