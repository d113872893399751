// Spring bones: the chains a document marks (data) and their swing after the pose (a pure simulation).
export { SPRING_DEFAULTS, type SpringChainSpec, type SpringSettings } from './springChain.types';
export { SpringSimulator } from './springSimulator';
