// simpleTexture.html, the reference lesson (handout, section 2): textures on the bundled meshes.
import { describeScenes } from '../harness/scenes.js';
import { SCENES } from './scenes/simpleTexture.js';

describeScenes('simpleTexture.html', SCENES);
