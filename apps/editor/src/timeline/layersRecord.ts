// Clip layers as the autosave stores them (EditState.layers): checked field by field before they are trusted,
// a SerializeError naming the first wrong one (`edit.layers[0].weight: …`). A clip index past the document's
// clips is kept: activeLayers leaves such a layer out, as it does after a clip is deleted.
import { json, type RuntimeLayer } from '@bonework/skeleton';

const { at, fail, member, readArray, readInteger, readNumber, readObject, readOneOf, readString } = json;

export function readLayers(value: unknown, path: string): RuntimeLayer[] {
  return readArray(value, path).map((item, i) => {
    const p = at(path, i);
    const o = readObject(item, p);
    const clip = readInteger(member(o, 'clip', p), at(p, 'clip'), 0);
    const mode = readOneOf(member(o, 'mode', p), at(p, 'mode'), ['override', 'additive'] as const);
    const weight = readNumber(member(o, 'weight', p), at(p, 'weight'));
    if (!(weight >= 0 && weight <= 1)) fail(at(p, 'weight'), `a layer's weight is 0 to 1, not ${weight}`);
    const maskValue = o.mask ?? null;
    const mask =
      maskValue === null
        ? null
        : readArray(maskValue, at(p, 'mask')).map((bone, k) => readString(bone, at(at(p, 'mask'), k)));
    return { clip, mode, weight, mask };
  });
}
