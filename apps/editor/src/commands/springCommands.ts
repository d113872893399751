// Spring bone commands: a chain marked from a root bone down (hair, a tail), its settings changed, unmarked.
// Each is one undo step; a refused edit (EditError: no bone below, a bone already in a chain, a bad setting)
// shows its message and changes nothing. The marks are document data: autosaved, in extras, and written as
// VRMC_springBone by the VRM export.
import { edits } from '@bonework/skeleton';
import type { EditState } from '../model/editState';
import type { Command } from './command';

const onRig = (label: string, edit: (rig: EditState['rig']) => EditState['rig']): Command => ({
  label,
  apply: (s) => ({ ...s, rig: edit(s.rig) }),
});

/** Marks the chain from `root` down through only children, named after the root. */
export const markSpringChainCommand = (root: string): Command =>
  onRig(`Mark spring chain "${root}"`, (rig) =>
    edits.addSpringChain(rig, { name: root, bones: edits.springChainDown(rig.skeleton, root) }),
  );

export const unmarkSpringChainCommand = (name: string): Command =>
  onRig(`Unmark spring chain "${name}"`, (rig) => edits.removeSpringChain(rig, name));

export type SpringNumber = 'stiffness' | 'gravityPower' | 'dragForce' | 'hitRadius';

export const setSpringSettingCommand = (name: string, key: SpringNumber, value: number): Command => ({
  label: `Spring chain "${name}": ${key} ${value}`,
  apply: (s) => {
    const chain = s.rig.springChains?.find((c) => c.name === name);
    if (chain && chain[key] === value) return s; // nothing changes: no undo step
    return { ...s, rig: edits.setSpringSettings(s.rig, name, { [key]: value }) };
  },
});
