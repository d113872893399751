// The weight report's one-click fixes and the influence limit as commands: each is one undo step over the
// whole document (packages/skeleton's edits.fixWeights / edits.setInfluenceLimit); a fix with nothing to do
// leaves the document as it is, so no step is recorded.
import { edits, type WeightFix } from '@bonework/skeleton';
import type { Command } from './command';

export const fixWeightsCommand = (fix: WeightFix): Command => ({
  label: edits.weightFixLabel(fix),
  apply: (state) => {
    const rig = edits.fixWeights(state.rig, fix);
    return rig === state.rig ? state : { ...state, rig };
  },
});

export const setInfluenceLimitCommand = (limit: 4 | 8): Command => ({
  label: `Influences per vertex: ${limit}`,
  apply: (state) => {
    const rig = edits.setInfluenceLimit(state.rig, limit);
    return rig === state.rig ? state : { ...state, rig };
  },
});
