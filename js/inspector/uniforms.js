// The uniforms of the inspector's copy, the ones its output function reads (glsl.js declares
// them): what the copy writes, how the value is coloured, and the range of the signed scale. They
// live beside the lesson material's own uniforms in the copy, so they are set from the page
// state here, not in the student's shader.

import * as THREE from 'three';
import { MODES } from './glsl.js';
import { showOf, vectorOf } from './choice.js';

/** The copy's own uniforms, as they are before any variable is shown. */
export const inspectUniforms = () => ({
  labInspectMode: { value: MODES.colour },
  labInspectShow: { value: 0 },
  labInspectPick: { value: 0 },
  labInspectSize: { value: 1 },
  labInspectRange: { value: 1 },
  labInspectColumn: { value: 0 },
  labInspectVector: { value: new THREE.Vector4(0, 0, 1, 0) },
});

/** Sets the colouring of `own` for `variable` as `state` chooses it; throws on a component it lacks. */
export function setColouring(own, variable, state) {
  const { show, pick } = showOf(variable, state.inspectAs);
  own.labInspectShow.value = show;
  own.labInspectPick.value = pick;
  own.labInspectSize.value = variable.size;
  own.labInspectColumn.value = state.inspectColumn;
  own.labInspectVector.value.fromArray(vectorOf(state.inspectVector));
}
