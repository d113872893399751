// The autosaved session as stored: two records, the document (rewritten after every edit) and the files it came
// from (rewritten only when another file is opened, so that editing a large model does not copy its file bytes
// again and again). What is read back is checked like a file before the editor trusts it: a record that fails is
// a SerializeError naming the field, and is set aside rather than half-restored or written over.
import { json, readRigDocument, readTransform, SerializeError } from '@bonework/skeleton';
import type { EditState, PoseEdits } from '../model/editState';
import type { FileSet } from '../model/fileSet';
import { readLayers } from '../timeline/layersRecord';

/**
 * Bumped when the records change shape: a record of a newer version is set aside, never misread. Version 2
 * keeps meshes, images and clips in records of their own (see sessionParts.ts); version 1 held them inline
 * and is still read.
 */
export const RECORD_VERSION = 2;

export interface DocumentRecord {
  readonly version: number;
  readonly edit: EditState;
  readonly dirty: boolean;
  readonly savedAt?: number;
}
export interface FilesRecord {
  readonly origin: FileSet | null;
  readonly lastOpened: FileSet | null;
}

export interface SavedSession {
  readonly edit: EditState;
  /** The files the document was opened from (for export and "Revert to saved"), null for a new document. */
  readonly origin: FileSet | null;
  /** What "Revert to saved" reopens. */
  readonly lastOpened: FileSet | null;
  /** Whether it had changes not yet exported when it was saved. */
  readonly dirty: boolean;
  /** When it was written (ms since epoch); null in records written before this was kept. */
  readonly savedAt?: number | null;
}

const { at, fail, member, readArray, readInteger, readNumber, readObject, readString } = json;

function readPose(value: unknown, path: string): PoseEdits {
  const pose = readObject(value, path);
  for (const [bone, transform] of Object.entries(pose)) readTransform(transform, at(path, bone));
  return pose as PoseEdits;
}

function readFileSet(value: unknown, path: string): FileSet | null {
  if (value === null || value === undefined) return null;
  const set = readObject(value, path);
  readString(member(set, 'name', path), at(path, 'name'));
  readArray(member(set, 'files', path), at(path, 'files')).forEach((f, i) => {
    const p = at(at(path, 'files'), i);
    const file = readObject(f, p);
    readString(member(file, 'name', p), at(p, 'name'));
    if (!(member(file, 'bytes', p) instanceof Uint8Array)) fail(at(p, 'bytes'), 'expected a Uint8Array');
  });
  return set as unknown as FileSet;
}

/** What a stored value is, in a few words (a record can be megabytes: never all of it). */
function kindOf(value: unknown): string {
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'an array';
  if (typeof value === 'string')
    return `a string (${JSON.stringify(value.slice(0, 40))}${value.length > 40 ? '…' : ''})`;
  return typeof value === 'object' ? 'an object' : `a ${typeof value}`;
}

/**
 * The session in the stored records, checked; null when there is none. Throws a SerializeError naming the field
 * when the records cannot be trusted (a future version, a damaged document, …).
 */
export function readSessionRecords(document: unknown, files: unknown): SavedSession | null {
  if (document === undefined) return null;
  if (typeof document !== 'object' || document === null || Array.isArray(document))
    fail('', `not a Bonework session: the record is ${kindOf(document)}`);
  const doc = readObject(document, '');
  const version = member(doc, 'version', '');
  if (typeof version === 'number' && Number.isInteger(version) && version > RECORD_VERSION)
    fail('version', `written by a newer Bonework (session version ${version}; this one reads up to ${RECORD_VERSION})`);
  readInteger(version, 'version', 1, RECORD_VERSION);
  const edit = readObject(member(doc, 'edit', ''), 'edit');
  readRigDocument(member(edit, 'rig', 'edit'), 'edit.rig');
  readPose(member(edit, 'pose', 'edit'), 'edit.pose');
  if (edit.layers !== undefined) readLayers(edit.layers, 'edit.layers');
  const dirty = member(doc, 'dirty', '');
  if (typeof dirty !== 'boolean') return fail('dirty', `expected true or false, got ${kindOf(dirty)}`);
  const savedAt = doc.savedAt === undefined || doc.savedAt === null ? null : readNumber(doc.savedAt, 'savedAt');
  let origin: FileSet | null = null;
  let lastOpened: FileSet | null = null;
  if (files !== undefined && files !== null) {
    const f = readObject(files, 'files');
    origin = readFileSet(f.origin, 'files.origin');
    lastOpened = readFileSet(f.lastOpened, 'files.lastOpened');
  }
  return { edit: edit as unknown as EditState, dirty, savedAt, origin, lastOpened };
}

/** The problem in words for the user: the field path and what is wrong with it. */
export function problemOf(error: unknown): string {
  if (error instanceof SerializeError) return error.message;
  return error instanceof Error ? `${error.name}: ${error.message}` : String(error);
}

const TYPED = { Float32Array, Uint32Array, Uint16Array, Uint8Array, Int8Array, Int16Array, Int32Array, Float64Array };

function base64(bytes: Uint8Array): string {
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(binary);
}

/**
 * A stored record as a JSON file the user can keep or send in a bug report: plain data as it is, each typed
 * array as {"$typed": "Float32Array", "base64": …} (its bytes, little-endian), and each number JSON cannot write
 * (NaN, ±Infinity, -0) as {"$number": "NaN"}, so that nothing is lost.
 */
export function recordToJson(record: unknown): string {
  return JSON.stringify(
    record,
    (_key, value: unknown) => {
      if (typeof value === 'number' && (!Number.isFinite(value) || Object.is(value, -0)))
        return { $number: Object.is(value, -0) ? '-0' : String(value) };
      if (!ArrayBuffer.isView(value) || value instanceof DataView) return value;
      const name = Object.keys(TYPED).find((n) => value instanceof TYPED[n as keyof typeof TYPED]) ?? 'Uint8Array';
      return { $typed: name, base64: base64(new Uint8Array(value.buffer, value.byteOffset, value.byteLength)) };
    },
    1,
  );
}

/** The inverse of recordToJson, for tests and for anyone who restores a record by hand. */
export function recordFromJson(text: string): unknown {
  return JSON.parse(text, (_key, value: unknown) => {
    if (value && typeof value === 'object' && '$number' in value) return Number((value as { $number: string }).$number);
    if (value && typeof value === 'object' && '$typed' in value && 'base64' in value) {
      const { $typed, base64: data } = value as { $typed: keyof typeof TYPED; base64: string };
      const bytes = Uint8Array.from(atob(data), (c) => c.charCodeAt(0));
      const Type = TYPED[$typed];
      return new Type(bytes.buffer, 0, bytes.byteLength / Type.BYTES_PER_ELEMENT);
    }
    return value;
  });
}
