// The FBX file checked before three.js's FBXLoader reads it. The loader trusts every offset and count: a
// truncated binary file can end its walk early and give a partial scene without a word, a compressed array
// that inflates to more than it declares (a zip bomb) takes all the memory, deep nesting overflows its
// recursion, and an old or unknown version is a bare Error. So the whole node tree is walked here first,
// without recursion, and every offset, property and array checked against the file; only then does the
// loader run. The walk also collects the model names (the loader strips ':' and '.' from them, so
// `mixamorig:Hips` would reach us as `mixamorigHips`).
import { unzlibSync } from 'three/examples/jsm/libs/fflate.module.js';
import { FbxError } from './fbxError';

const UTF8 = new TextDecoder();

export interface FbxLayout {
  readonly format: 'binary' | 'ascii';
  /** 7400 for FBX 7.4. */
  readonly version: number;
  /** Every Model's name as the file spells it. */
  readonly modelNames: readonly string[];
  /** Whether any Model is a LimbNode (a skeleton bone). */
  readonly hasLimbNodes: boolean;
}

const BINARY_MAGIC = 'Kaydara FBX Binary  \0';
const MIN_VERSION = 7000;
const MAX_VERSION = 7999;
const MAX_DEPTH = 256;
const FOOTER_BYTES = 160;
/** Elements in all arrays together: the loader turns them into plain JS arrays (8+ bytes each). */
const MAX_ELEMENTS = 64_000_000;
const MAX_FILE_BYTES = 512 * 1024 * 1024;
const ELEMENT_SIZE: Record<string, number> = { b: 1, c: 1, i: 4, f: 4, l: 8, d: 8 };
const SCALAR_SIZE: Record<string, number> = { C: 1, Y: 2, I: 4, F: 4, L: 8, D: 8 };

/** Checks the whole file; returns its format, version and model names, or throws an FbxError naming the part. */
export function checkFbx(bytes: Uint8Array): FbxLayout {
  if (bytes.length > MAX_FILE_BYTES)
    throw new FbxError('too-large', 'file', `${bytes.length} bytes is more than ${MAX_FILE_BYTES} bytes`);
  if (bytes.length >= BINARY_MAGIC.length && ascii(bytes, 0, BINARY_MAGIC.length) === BINARY_MAGIC)
    return checkBinary(bytes);
  if (bytes.length >= 18 && ascii(bytes, 0, 18) === 'Kaydara FBX Binary')
    throw new FbxError('bad-magic', 'header', 'the binary FBX magic is damaged');
  return checkAscii(bytes);
}

function ascii(bytes: Uint8Array, from: number, to: number): string {
  let s = '';
  for (let i = from; i < to; i++) s += String.fromCharCode(bytes[i]);
  return s;
}

function checkBinary(bytes: Uint8Array): FbxLayout {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const size = bytes.length;
  if (size < 27) throw new FbxError('truncated', 'header', 'the file ends inside the 27-byte header');
  if (bytes[21] !== 0x1a || bytes[22] !== 0)
    throw new FbxError('bad-magic', 'header', 'the binary FBX magic is damaged');
  const version = view.getUint32(23, true);
  if (version < MIN_VERSION || version > MAX_VERSION)
    throw new FbxError(
      'unsupported-version',
      'header',
      `version ${version}: FBX 7.x (7000–7999) is read (save as FBX 7.4 or later)`,
    );
  const wide = version >= 7500;
  const headerLength = wide ? 25 : 13;
  const u = (at: number) => (wide ? Number(view.getBigUint64(at, true)) : view.getUint32(at, true));
  const modelNames: string[] = [];
  let hasLimbNodes = false;
  let elements = 0;
  /** End offsets of the open nodes, innermost last, with their names for messages. */
  const open: { end: number; name: string }[] = [];
  let at = 27;
  for (;;) {
    const parent = open[open.length - 1];
    if (parent && at === parent.end) {
      open.pop();
      continue;
    }
    const where = parent ? `node "${parent.name}" (byte ${at})` : `top level (byte ${at})`;
    if (at + headerLength > size) throw new FbxError('truncated', where, 'the file ends inside a node header');
    const end = u(at);
    const propertyCount = u(at + (wide ? 8 : 4));
    const propertyBytes = u(at + (wide ? 16 : 8));
    const nameLength = bytes[at + headerLength - 1];
    if (end === 0) {
      // A null record closes the list of nodes it is in.
      at += headerLength;
      if (!parent) break;
      if (at !== parent.end)
        throw new FbxError('bad-structure', where, `a node list ends at byte ${at}, its node at ${parent.end}`);
      open.pop();
      continue;
    }
    const name = ascii(bytes, at + headerLength, Math.min(size, at + headerLength + nameLength));
    const part = `node "${name}" (byte ${at})`;
    const limit = parent ? parent.end : size;
    if (end > size) throw new FbxError('truncated', part, `ends at byte ${end}, the file at ${size}`);
    if (end <= at || end > limit)
      throw new FbxError('bad-structure', part, `its end (byte ${end}) is outside its parent (to byte ${limit})`);
    let p = at + headerLength + nameLength;
    const propertiesEnd = p + propertyBytes;
    if (propertiesEnd > end)
      throw new FbxError('bad-structure', part, `its properties (${propertyBytes} bytes) run past its end`);
    const strings: string[] = [];
    for (let k = 0; k < propertyCount; k++) {
      if (p >= propertiesEnd)
        throw new FbxError('bad-structure', part, `property ${k} of ${propertyCount} is past its property list`);
      const type = String.fromCharCode(bytes[p]);
      p += 1;
      const room = propertiesEnd - p;
      if (type in SCALAR_SIZE) {
        p += SCALAR_SIZE[type];
        if ((type === 'D' || type === 'F') && p <= propertiesEnd) {
          const v = type === 'D' ? view.getFloat64(p - 8, true) : view.getFloat32(p - 4, true);
          if (!Number.isFinite(v)) throw new FbxError('bad-number', part, `property ${k} is ${v}`);
        }
      } else if (type === 'S' || type === 'R') {
        if (room < 4) throw new FbxError('bad-structure', part, `property ${k} is cut`);
        const length = view.getUint32(p, true);
        if (length > room - 4) throw new FbxError('bad-structure', part, `property ${k} runs past its property list`);
        if (type === 'S') strings.push(UTF8.decode(bytes.subarray(p + 4, p + 4 + length)));
        p += 4 + length;
      } else if (type in ELEMENT_SIZE) {
        if (room < 12) throw new FbxError('bad-structure', part, `array property ${k} is cut`);
        const count = view.getUint32(p, true);
        const encoding = view.getUint32(p + 4, true);
        const stored = view.getUint32(p + 8, true);
        const expanded = count * ELEMENT_SIZE[type];
        if (stored > room - 12)
          throw new FbxError('bad-structure', part, `array property ${k} (${stored} bytes) runs past its node`);
        elements += count;
        if (elements > MAX_ELEMENTS)
          throw new FbxError('too-large', part, `more than ${MAX_ELEMENTS} array elements in the file`);
        const data = bytes.subarray(p + 12, p + 12 + stored);
        if (encoding === 0) {
          if (stored !== expanded)
            throw new FbxError('bad-structure', part, `array property ${k}: ${count} elements in ${stored} bytes`);
        } else if (encoding === 1) {
          if (!inflatesTo(data, expanded))
            throw new FbxError(
              'bad-structure',
              part,
              `array property ${k}: its compressed data is not ${count} elements (${expanded} bytes)`,
            );
        } else {
          throw new FbxError('bad-structure', part, `array property ${k}: unknown encoding ${encoding}`);
        }
        p += 12 + stored;
      } else {
        throw new FbxError('bad-structure', part, `property ${k} has the unknown type "${type}"`);
      }
      if (p > propertiesEnd) throw new FbxError('bad-structure', part, `property ${k} runs past its property list`);
    }
    if (p !== propertiesEnd)
      throw new FbxError('bad-structure', part, `its properties fill ${p - at} bytes, not ${propertyBytes}`);
    // Model: id, "name\0\x01Model", kind ("LimbNode" for a bone, "Mesh", "Null"…).
    if (name === 'Model' && strings.length >= 2) {
      modelNames.push(strings[0].split('\0')[0]);
      if (strings[1] === 'LimbNode') hasLimbNodes = true;
    }
    if (p < end) {
      if (open.length >= MAX_DEPTH) throw new FbxError('too-large', part, `nodes nested deeper than ${MAX_DEPTH}`);
      open.push({ end, name });
      at = p;
    } else {
      at = end;
    }
  }
  // The footer (an id, padding, the version again and zeros: 160 bytes or more) is where the loader stops.
  if (size - at < FOOTER_BYTES)
    throw new FbxError(
      'truncated',
      'footer',
      `the file ends ${size - at} bytes after its last node, inside the footer`,
    );
  return { format: 'binary', version, modelNames, hasLimbNodes };
}

/** Whether zlib `data` inflates to exactly `length` bytes: written into a buffer of that size plus one, so a
 * stream that inflates to more is caught without allocating what it would expand to. */
function inflatesTo(data: Uint8Array, length: number): boolean {
  const out = new Uint8Array(length + 1);
  try {
    return unzlibSync(data, { out }).length === length;
  } catch {
    return false;
  }
}

function checkAscii(bytes: Uint8Array): FbxLayout {
  const text = UTF8.decode(bytes);
  const head = text.slice(0, 4096);
  if (!/^\uFEFF?\s*;\s*FBX\s/.test(head) && !/FBXHeaderExtension\s*:/.test(head))
    throw new FbxError('bad-magic', 'header', 'neither a binary FBX nor an ASCII FBX ("; FBX …" / FBXHeaderExtension)');
  const match = /FBXVersion:\s*(\d+)/.exec(text.slice(0, 65536));
  if (!match) throw new FbxError('bad-structure', 'FBXHeaderExtension', 'no FBXVersion');
  const version = Number(match[1]);
  if (version < MIN_VERSION || version > MAX_VERSION)
    throw new FbxError('unsupported-version', 'FBXHeaderExtension', `version ${version}: FBX 7.x (7000–7999) is read`);
  // Braces must balance: the loader's text parser leaves an unclosed node silently open.
  let depth = 0;
  let line = 1;
  let inString = false;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c === 10) {
      line++;
      inString = false;
    } else if (c === 34) inString = !inString;
    else if (!inString && c === 123) {
      if (++depth > MAX_DEPTH) throw new FbxError('too-large', `line ${line}`, `nodes nested deeper than ${MAX_DEPTH}`);
    } else if (!inString && c === 125) {
      if (--depth < 0) throw new FbxError('bad-structure', `line ${line}`, 'a "}" closes no node');
    }
  }
  if (depth !== 0) throw new FbxError('truncated', `line ${line}`, `the file ends with ${depth} node(s) still open`);
  const modelNames: string[] = [];
  let hasLimbNodes = false;
  for (const m of text.matchAll(/^\s*Model:\s*\d+\s*,\s*"Model::([^"]*)"\s*,\s*"(\w+)"/gm)) {
    modelNames.push(m[1]);
    if (m[2] === 'LimbNode') hasLimbNodes = true;
  }
  return { format: 'ascii', version, modelNames, hasLimbNodes };
}
