// Opens a file set in the import worker, so that preflight and conversion never block the page, and rebuilds
// what the worker could not send: the GltfError (for its code and hint) and the source export writes back into.
import type { FileSet } from '../model/fileSet';
import { loadGltfIo, NoModelError, sourceOf, type OpenedModel } from './gltfFiles';
import type { ImportFailure, ImportReply, ImportRequest, ImportStage } from './importProtocol';

export class ImportCancelled extends Error {
  override readonly name = 'ImportCancelled';
}

/**
 * The worker between imports: it keeps gltf-io loaded (parsing it again for every open cost seconds on a busy
 * machine, more with the dev server's unbundled modules). A cancelled or crashed worker is not kept.
 */
let idle: Worker | null = null;

const startWorker = () => new Worker(new URL('./importWorker.ts', import.meta.url), { type: 'module', name: 'import' });

/** Imports `set` in the import worker; `onStage` as it goes. `cancel()` stops it and rejects with ImportCancelled. */
export function importInWorker(
  set: FileSet,
  onStage: (stage: ImportStage) => void = () => undefined,
): { result: Promise<OpenedModel>; cancel(): void } {
  const worker = idle ?? startWorker();
  idle = null;
  const release = () => {
    worker.onmessage = worker.onerror = null;
    if (idle) worker.terminate();
    else idle = worker;
  };
  let reject: (e: Error) => void = () => undefined;
  const result = new Promise<OpenedModel>((resolve, fail) => {
    reject = fail;
    worker.onmessage = (event: MessageEvent<ImportReply>) => {
      const m = event.data;
      if (m.type === 'progress') return onStage(m.stage);
      release();
      if (m.type === 'done')
        resolve({
          document: m.document,
          source: m.mapping ? sourceOf(set, m.document, m.mapping) : null,
          warnings: m.warnings,
        });
      else void errorOf(m.error).then(fail);
    };
    worker.onerror = (event) => {
      worker.terminate();
      fail(new Error(event.message || 'the import worker stopped (out of memory?)'));
    };
  });
  // The worker gets its own copy of the bytes, moved rather than cloned (cloning 56 MB held the page ~1 s); the
  // page keeps the set for export, autosave and Revert.
  const copy = set.files.map((f) => ({ name: f.name, bytes: f.bytes.slice() }));
  const request: ImportRequest = { set: { name: set.name, files: copy } };
  worker.postMessage(
    request,
    copy.map((f) => f.bytes.buffer),
  );
  return {
    result,
    cancel: () => {
      worker.terminate();
      reject(new ImportCancelled('cancelled'));
    },
  };
}

/** The worker's error as the error the import would have thrown here. */
export async function errorOf(failure: ImportFailure): Promise<Error> {
  if (failure.name === 'GltfError' && failure.code !== undefined) {
    const { GltfError } = await loadGltfIo();
    const path = failure.path ?? '';
    const detail =
      path && failure.message.startsWith(`${path}: `) ? failure.message.slice(path.length + 2) : failure.message;
    return new GltfError(failure.code as ConstructorParameters<typeof GltfError>[0], path, detail);
  }
  if (failure.name === 'NoModelError') return Object.assign(new NoModelError([]), { message: failure.message });
  return Object.assign(new Error(failure.message), { name: failure.name });
}
