// Messages between the editor and the import worker. Plain data and typed arrays only (structured clone):
// the worker sends the model and how it maps onto the file; the glTF-Transform Document stays behind (it is a
// graph of class instances) and is parsed again from the kept bytes when an export first needs it.
import type { GltfSource } from '@bonework/gltf-io';
import type { RigDocument } from '@bonework/skeleton';
import type { FileSet } from '../model/fileSet';

/** How the model maps onto the file's lists: the source without its Document and model. */
export type SourceMapping = Omit<GltfSource, 'gltf' | 'imported'>;

export interface ImportRequest {
  readonly set: FileSet;
}

/** An error as it crossed the worker boundary: a GltfError keeps its code and path. */
export interface ImportFailure {
  readonly name: string;
  readonly message: string;
  readonly code?: string;
  readonly path?: string;
}

export type ImportReply =
  | { readonly type: 'progress'; readonly stage: ImportStage }
  | {
      readonly type: 'done';
      readonly document: RigDocument;
      /** Null for a file with no glTF source (FBX). */
      readonly mapping: SourceMapping | null;
      readonly warnings: readonly string[];
    }
  | { readonly type: 'error'; readonly error: ImportFailure };

/** What the worker is doing, in order. */
export type ImportStage = 'loading' | 'reading' | 'sending';

/** Every ArrayBuffer under `value`, once each (a second listing of one buffer would fail the transfer). */
export function transferablesOf(value: unknown): ArrayBuffer[] {
  const buffers = new Set<ArrayBuffer>();
  const seen = new Set<object>();
  // An explicit stack: the walk does not recurse, whatever the shape of the data.
  const stack: unknown[] = [value];
  while (stack.length > 0) {
    const item = stack.pop();
    if (typeof item !== 'object' || item === null || seen.has(item)) continue;
    seen.add(item);
    if (ArrayBuffer.isView(item)) {
      if (item.buffer instanceof ArrayBuffer) buffers.add(item.buffer);
    } else if (Array.isArray(item)) {
      for (const v of item) if (typeof v === 'object') stack.push(v);
    } else {
      for (const v of Object.values(item)) if (typeof v === 'object') stack.push(v);
    }
  }
  return [...buffers];
}

/** An error as plain data for the page (an Error's own fields, and a GltfError's code and path). */
export function failureOf(error: unknown): ImportFailure {
  const e = error as { name?: unknown; message?: unknown; code?: unknown; path?: unknown } | null;
  return {
    name: typeof e?.name === 'string' ? e.name : 'Error',
    message: typeof e?.message === 'string' ? e.message : String(error),
    ...(typeof e?.code === 'string' ? { code: e.code } : {}),
    ...(typeof e?.path === 'string' ? { path: e.path } : {}),
  };
}
