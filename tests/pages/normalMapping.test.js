// normalMapping.html (handout, section 5): tangent-space normal map, reference screenshots.
import { describeScenes } from '../harness/scenes.js';
import { SCENES } from './scenes/normalMapping.js';

describeScenes('normalMapping.html', SCENES);
