// Der deutsche Katalog: Schlüssel für Schlüssel wie en.ts (der Typ und ein Unit-Test halten beide gleich).
import type { Catalogue } from './en';

const DAMAGED =
  'Die Datei ist beschädigt oder von einem fehlerhaften Exporter geschrieben: Exportiere sie erneut aus deinem 3D-Programm (der Khronos glTF Validator zeigt die Einzelheiten).';

export const de: Catalogue = {
  language: {
    label: 'Sprache',
    hint: 'Wird auf diesem Gerät gespeichert. Beim ersten Mal gilt die Sprache des Browsers.',
  },
  toolbar: {
    label: 'Hauptwerkzeugleiste',
    file: 'Datei',
    history: 'Verlauf',
    mode: 'Modus',
    help: 'Hilfe',
    new: 'Neu',
    open: 'Öffnen…',
    openFile: 'Datei öffnen',
    import: 'Importieren',
    openSample: 'Beispiel öffnen',
    samples: 'Beispiele…',
    revert: 'Gespeicherte Fassung',
    export: 'Exportieren…',
    exportTitle: 'Für eine Engine exportieren: glTF, Godot, Unity, Unreal, VRM',
    exportGlb: 'GLB exportieren',
    exportGltf: 'glTF exportieren',
    undo: 'Rückgängig',
    undoTitle: 'Rückgängig (Strg+Z)',
    undoNamedTitle: '{{label}} rückgängig (Strg+Z)',
    redo: 'Wiederholen',
    redoTitle: 'Wiederholen (Strg+Umschalt+Z)',
    redoNamedTitle: '{{label}} wiederholen (Strg+Umschalt+Z)',
    shortcuts: 'Tastenkürzel',
    shortcutsTitle: 'Tastenkürzel (?)',
    about: 'Über',
    more: 'Mehr',
    moreTitle: 'Die Bedienelemente, die nicht ins Fenster passen',
    moreMenu: 'Weitere Werkzeuge',
  },
  modes: {
    object: 'Objekt',
    edit: 'Bearbeiten',
    pose: 'Pose',
    'weight-paint': 'Gewichte malen',
  },
  samples: {
    fox: 'Geriggtes Beispiel (Fuchs)',
    unrigged: 'Beispiel ohne Rig',
    apose: 'Beispiel ohne Rig in A-Pose',
    layered: 'Beispiel in Schichten (Körper, Jacke, Augen)',
  },
  dialog: {
    close: 'Schließen',
    cancel: 'Abbrechen',
    dismiss: 'Ausblenden',
    dismissWarnings: 'Warnungen ausblenden',
    warningsLabel: 'Warnungen zur geöffneten Datei',
    loading: 'Datei wird geladen',
  },
  about: {
    title: 'Über Bonework',
    summary: 'Ein Rigging-Studio im Browser: glTF hinein, Skelett, Gewichte und Animation, glTF hinaus.',
    settings: 'Einstellungen',
    samples: 'Beispielmodelle',
    fox: '<0>Fuchs</0> — Low-Poly-Fuchs von PixelMannen (CC0 1.0); Rig und Animation von @tomkranis (CC BY 4.0); glTF-Umwandlung von @AsoboStudio und @scurest. Aus den Khronos glTF Sample Models. Siehe <1>models/Fox.LICENSE.md</1>.',
    unrigged:
      '<0>Humanoid ohne Rig</0> — von Bonework erzeugt (<1>scripts/make-unrigged-sample.ts</1>), CC0 1.0. Siehe <2>models/unrigged-humanoid.LICENSE.md</2>.',
    apose:
      '<0>Humanoid ohne Rig in A-Pose</0> (Arme um 45° gesenkt) — von Bonework erzeugt (<1>scripts/make-unrigged-sample.ts</1>), CC0 1.0. Siehe <2>models/unrigged-humanoid-apose.LICENSE.md</2>.',
    layered:
      '<0>Humanoid in Schichten</0> (Körper, Jacke, Augen) — von Bonework erzeugt (<1>scripts/make-layered-sample.ts</1>), CC0 1.0. Siehe <2>models/layered-humanoid.LICENSE.md</2>.',
  },
  status: {
    mode: '{{mode}}-Modus',
    nodes_one: '{{count, number}} Knoten',
    nodes_other: '{{count, number}} Knoten',
    vertices_one: '{{count, number}} Eckpunkt',
    vertices_other: '{{count, number}} Eckpunkte',
    clips_one: '{{count, number}} Clip',
    clips_other: '{{count, number}} Clips',
    autosaveTitle: 'Deine Arbeit wird nach jeder Änderung in diesem Browser (IndexedDB) gespeichert',
    notExported: ' · nicht exportiert',
  },
  panels: {
    outliner: 'Gliederung',
    properties: 'Eigenschaften',
    hide: '{{panel}} ausblenden',
    hideTitle: '{{panel}} ausblenden (die Ansicht bekommt den Platz)',
    show: '{{panel}} einblenden',
  },
  shortcutsDialog: {
    title: 'Tastenkürzel',
    viewport: 'Ansicht: Ziehen mit links dreht, mit rechts verschiebt, das Mausrad zoomt, ein Klick wählt aus.',
  },
  errors: {
    fileCause: '{{file}}: {{message}}',
    gltf: {
      truncated:
        'Die Datei endet zu früh, vermutlich beim Herunterladen oder Kopieren abgeschnitten: Lade oder exportiere sie erneut.',
      'bad-magic':
        'Die Datei ist kein glTF-Binärformat (GLB): Exportiere sie erneut als .glb, oder öffne die .gltf mit ihren Dateien.',
      'bad-version': 'Hier öffnen nur glTF-2.0-Dateien: Exportiere das Modell erneut als glTF 2.0 (.glb oder .gltf).',
      'bad-json':
        'Die .gltf ist kein lesbarer JSON-Text: Exportiere sie erneut, oder öffne die .glb-Fassung des Modells.',
      'out-of-bounds': DAMAGED,
      'bad-reference': DAMAGED,
      'joint-out-of-range':
        'Die Skin-Gewichte verweisen auf Knochen, die es nicht gibt: Exportiere das Modell erneut mit Armature und Skin.',
      'bad-weights':
        'Einige Skin-Gewichte sind ungültig: Normalisiere die Gewichte in deinem 3D-Programm und exportiere erneut.',
      'node-cycle': DAMAGED,
      'multiple-parents': DAMAGED,
      'missing-resource':
        'Das Modell hält seine Daten in anderen Dateien: Öffne es zusammen mit den Dateien, die es nennt (alle auswählen oder zusammen hineinziehen), oder exportiere es erneut als eine eigenständige .glb.',
      'bad-uri': 'In der Datei eingebettete Daten sind beschädigt: Exportiere sie erneut.',
      'network-uri':
        'Hier wird nichts heruntergeladen: Speichere die genannte Datei neben der .gltf und öffne beide zusammen.',
      'outside-folder':
        'Die .gltf nennt eine Datei außerhalb ihres eigenen Ordners: Lege diese Datei neben die .gltf, korrigiere den Pfad in der Datei (oder exportiere sie erneut) und öffne beide zusammen.',
      'unsupported-extension':
        'Die Datei braucht eine glTF-Erweiterung, die dieser Editor nicht lesen kann: Exportiere sie erneut ohne diese Erweiterung (zum Beispiel ohne Kompression).',
      'absurd-count': DAMAGED,
      'count-mismatch': DAMAGED,
      'too-deep':
        'Die Datei verschachtelt ihre Knoten oder Extras tiefer als jedes echte Modell, ist also beschädigt oder soll Loader zum Absturz bringen: Exportiere sie erneut aus deinem 3D-Programm.',
      'bad-animation':
        'Eine Animation in der Datei ist kaputt: Korrigiere oder entferne sie in deinem 3D-Programm und exportiere erneut.',
      invalid: DAMAGED,
    },
    glb: {
      'network-uri':
        'Hier wird nichts heruntergeladen, und diese .glb nennt eine Datei im Web: Exportiere das Modell erneut als eine eigenständige .glb, mit Texturen und Daten darin.',
    },
    noModel:
      'Wähle eine .glb- oder .fbx-Datei, oder eine .gltf zusammen mit ihren .bin- und Bilddateien. Andere Formate (OBJ, BLEND) müssen erst nach glTF umgewandelt werden, z. B. durch einen Export aus Blender.',
    fbx: 'Exportiere die FBX erneut als binäre FBX 7.4 oder neuer mit ihrer Armature (Blender: Datei › Exportieren › FBX), oder exportiere sie stattdessen als glTF (.glb).',
    unknown: 'Exportiere die Datei erneut; schlägt es weiter fehl, prüfe sie mit dem Khronos glTF Validator.',
    missingTexture: 'Um die Textur zu sehen, öffne das Modell erneut zusammen mit {{file}}.',
    notAnImage:
      'Die Texturdatei ist kein echtes {{format}}-Bild: Speichere sie in einem Bildprogramm erneut und öffne das Modell dann wieder mit ihr.',
  },
};
