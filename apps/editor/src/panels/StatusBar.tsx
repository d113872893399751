import { MODES } from '../store/uiSlice';
import { useEditor } from '../store/store';
import { autosaveText } from './autosaveText';

export function StatusBar() {
  const status = useEditor((s) => s.status);
  const mode = useEditor((s) => s.mode);
  const rig = useEditor((s) => s.edit.rig);
  const dirty = useEditor((s) => s.revision !== s.savedRevision);
  const autosave = useEditor((s) => s.autosave);
  const vertices = rig.meshes.reduce((n, m) => n + m.primitives.reduce((k, p) => k + p.vertexCount, 0), 0);
  return (
    <footer className="statusbar">
      <span role="status" className="status-text">
        {status}
      </span>
      <span>
        {rig.name}
        {dirty ? ' •' : ''}
      </span>
      <span>{MODES.find((m) => m.id === mode)!.label} mode</span>
      <span>
        {count(rig.skeleton.bones.length, 'node')} · {count(vertices, 'vertex', 'vertices')} ·{' '}
        {count(rig.clips.length, 'clip')}
      </span>
      <span title="Your work is kept in this browser (IndexedDB) after every edit">
        {autosaveText(autosave)}
        {dirty ? ' · not exported' : ''}
      </span>
    </footer>
  );
}

const count = (n: number, one: string, many = `${one}s`) => `${n.toLocaleString('en')} ${n === 1 ? one : many}`;
