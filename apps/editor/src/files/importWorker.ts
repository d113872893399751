// Import (preflight and conversion to the rig model) off the main thread: a huge or hostile file keeps the
// worker busy, never the page. One request at a time; the page reuses the worker for the next one, and
// cancelling terminates it.
/// <reference lib="webworker" />
import type { GltfSource } from '@bonework/gltf-io';
import { loadGltfIo, openModelSet } from './gltfFiles';
import { failureOf, transferablesOf, type ImportReply, type ImportRequest, type SourceMapping } from './importProtocol';

const scope = self as unknown as DedicatedWorkerGlobalScope;
const reply = (message: ImportReply, transfer: Transferable[] = []) => scope.postMessage(message, transfer);

scope.onmessage = async (event: MessageEvent<ImportRequest>) => {
  try {
    reply({ type: 'progress', stage: 'loading' });
    await loadGltfIo();
    reply({ type: 'progress', stage: 'reading' });
    const { document, source, warnings } = await openModelSet(event.data.set);
    reply({ type: 'progress', stage: 'sending' });
    // The model's arrays move to the page instead of being copied (the worker keeps nothing of an import).
    reply({ type: 'done', document, mapping: source ? mappingOf(source) : null, warnings }, transferablesOf(document));
  } catch (error) {
    reply({ type: 'error', error: failureOf(error) });
  }
};

function mappingOf(source: GltfSource): SourceMapping {
  const { nodeOfBone, nodeNames, primitiveOf, channelsOf, animationNames } = source;
  return { nodeOfBone, nodeNames, primitiveOf, channelsOf, animationNames };
}
