// Resource resolution for the preflight: data: URIs, network URIs, lookups by relative URI.
import { describe, expect, it } from 'vitest';
import { decodeDataUri, isNetworkUri, lookupResource } from '../src/resources';

describe('resources', () => {
  it('decodes base64 and percent-encoded data: URIs, and refuses malformed ones', () => {
    expect([...decodeDataUri('data:application/octet-stream;base64,AAEC/w==')!]).toEqual([0, 1, 2, 255]);
    expect(new TextDecoder().decode(decodeDataUri('data:,a%20b')!)).toBe('a b');
    expect(decodeDataUri('data:application/octet-stream;base64,AA$=')).toBeNull();
    expect(decodeDataUri('data:application/octet-stream;base64,A')).toBeNull();
    expect(decodeDataUri('data:no-comma')).toBeNull();
  });

  it('tells network URIs from relative paths', () => {
    for (const uri of [
      'https://x.test/a.bin',
      'http://x/a.bin',
      '//cdn.test/a.bin',
      'file:///etc/passwd',
      'ftp://x/y',
    ]) {
      expect(isNetworkUri(uri)).toBe(true);
    }
    for (const uri of ['a.bin', 'sub/a b.bin', './a.bin', '../a.bin', 'data:,x', 'C:\\models\\a.bin']) {
      expect(isNetworkUri(uri)).toBe(false);
    }
  });

  it('looks files up verbatim, percent-decoded and without ./, in a Map or a function', () => {
    const bytes = new Uint8Array([1]);
    const map = new Map([['my model.bin', bytes]]);
    expect(lookupResource(map, 'my%20model.bin')).toBe(bytes);
    expect(lookupResource(map, './my%20model.bin')).toBe(bytes);
    expect(lookupResource(map, 'my model.bin')).toBe(bytes);
    expect(lookupResource(map, 'other.bin')).toBeUndefined();
    expect(lookupResource(map, '%E0%A4%A')).toBeUndefined(); // malformed escape: no throw
    expect(lookupResource((uri) => (uri === 'a.bin' ? bytes : undefined), './a.bin')).toBe(bytes);
  });
});
