import { PlatformIO, Logger, Verbosity, type Document, type JSONDocument } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { keepWhatTheWriterDrops } from './fidelity';
import { VrmExtension } from './export/presets/vrm';
import { VrmSpringBoneExtension } from './export/presets/vrmSpringBone';

/**
 * An I/O for glTF-Transform that never touches the network or the file system: bytes in, bytes out.
 * ALL_EXTENSIONS are registered so that extensions glTF-Transform understands survive a round trip.
 */
class MemoryIO extends PlatformIO {
  protected override async readURI(uri: string): Promise<never> {
    // Resources are resolved by gltf-io before glTF-Transform sees the JSON (see read.ts).
    throw new Error(`unresolved resource "${uri}"`);
  }
  protected override resolve(base: string, path: string): string {
    return base ? `${base}/${path}` : path;
  }
  protected override dirname(uri: string): string {
    const slash = uri.lastIndexOf('/');
    return slash < 0 ? '' : uri.slice(0, slash);
  }
  /** Every write (writeBinary goes through here too) keeps what glTF-Transform's writer drops (fidelity.ts). */
  override async writeJSON(
    document: Document,
    options?: Parameters<PlatformIO['writeJSON']>[1],
  ): Promise<JSONDocument> {
    const finish = keepWhatTheWriterDrops(document);
    const written = await super.writeJSON(document, options);
    finish(written.json);
    return written;
  }
}

/** What glTF-Transform keeps through import and export; any other extension is dropped when the file is read. */
export const WRITABLE_EXTENSIONS: ReadonlySet<string> = new Set(ALL_EXTENSIONS.map((e) => e.EXTENSION_NAME));

let shared: MemoryIO | null = null;

/** The one shared, silent, extension-aware glTF-Transform I/O. */
export function gltfIO(): PlatformIO {
  if (!shared) {
    shared = new MemoryIO();
    // VRMC_vrm is written by the VRM preset only (its read does nothing: a VRM's map is rebuilt from the roles).
    shared
      .setLogger(new Logger(Verbosity.SILENT))
      .registerExtensions([...ALL_EXTENSIONS, VrmExtension, VrmSpringBoneExtension]);
  }
  return shared;
}
