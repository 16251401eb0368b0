// envMapping.html (handout, section 4): reflection of the cube map, reference screenshots.
import { describeScenes } from '../harness/scenes.js';
import { SCENES } from './scenes/envMapping.js';

describeScenes('envMapping.html', SCENES);
