import { describe, expect, it } from 'vitest';
import { parentQuery, parseOrigin, readEmbedTrust, trustedOrigin, withParent } from '../../src/ui/embed/origins';

describe('parseOrigin', () => {
  it('does accept scheme://host[:port] and normalise it as the browser writes origins', () => {
    expect(parseOrigin('https://slides.example.org')).toEqual({ origin: 'https://slides.example.org' });
    expect(parseOrigin('http://127.0.0.1:8080/')).toEqual({ origin: 'http://127.0.0.1:8080' });
    expect(parseOrigin('HTTPS://Slides.Example.org:443')).toEqual({ origin: 'https://slides.example.org' });
    expect(parseOrigin('http://[::1]:3000')).toEqual({ origin: 'http://[::1]:3000' });
  });

  it('does refuse paths, queries, credentials, other schemes, "*" and "null"', () => {
    for (const bad of [
      'https://slides.example.org/deck',
      'https://slides.example.org?x',
      'https://a@slides.example.org',
      'ftp://slides.example.org',
      'slides.example.org',
      '*',
      'null',
      'https://',
      'javascript:alert(1)',
    ]) {
      expect(parseOrigin(bad), bad).toEqual({
        problem: expect.stringMatching(/^parent: expected an origin such as https:/),
      });
    }
  });
});

describe('readEmbedTrust', () => {
  it('does read parent= from the link, and say why a value that is not an origin is not used', () => {
    expect(readEmbedTrust(new URLSearchParams('embed&parent=https://deck.example'))).toEqual({
      parent: 'https://deck.example',
      problem: null,
    });
    expect(readEmbedTrust(new URLSearchParams('embed'))).toEqual({ parent: null, problem: null });
    const bad = readEmbedTrust(new URLSearchParams('embed&parent=https://deck.example/talk.html'));
    expect(bad.parent).toBeNull();
    expect(bad.problem).toMatch(/got "https:\/\/deck\.example\/talk\.html"$/);
  });
});

describe('readEmbedTrust with parent= twice', () => {
  it('does refuse a repeated parent=, naming both, instead of letting one win', () => {
    const trust = readEmbedTrust(
      parentQuery('#/lesson/ccd/2?embed&parent=https://a.example&parent=https://evil.example', ''),
    );
    expect(trust).toEqual({
      parent: null,
      problem: 'parent: given 2 times ("https://a.example", "https://evil.example"): give one origin',
    });
  });
});

describe('parentQuery', () => {
  it("does keep every parent= of the hash, and falls back to the page's query when the hash has none", () => {
    expect(parentQuery('#/lesson/a/1?embed&parent=x&parent=y', '?parent=z').getAll('parent')).toEqual(['x', 'y']);
    expect(parentQuery('#/lesson/a/1?embed', '?parent=z').getAll('parent')).toEqual(['z']);
    expect(parentQuery('#/lesson/a/1', '').getAll('parent')).toEqual([]);
  });
});

describe('trustedOrigin', () => {
  it("does trust the parent when given, else the embed's own origin, and never an opaque one", () => {
    expect(trustedOrigin({ parent: 'https://deck.example', problem: null }, 'https://kinelab.example')).toBe(
      'https://deck.example',
    );
    expect(trustedOrigin({ parent: null, problem: null }, 'https://kinelab.example')).toBe('https://kinelab.example');
    expect(trustedOrigin({ parent: null, problem: null }, 'null')).toBeNull();
  });
});

describe('withParent', () => {
  it('does keep parent= in a rewritten hash, readable, and leave a link without one alone', () => {
    const trust = { parent: 'http://127.0.0.1:8080', problem: null };
    expect(withParent('#/lesson/ccd/3?embed', trust)).toBe('#/lesson/ccd/3?embed&parent=http://127.0.0.1:8080');
    expect(withParent('#/lesson/ccd/3', trust)).toBe('#/lesson/ccd/3?parent=http://127.0.0.1:8080');
    const query = new URLSearchParams(withParent('#/x?embed', trust).split('?')[1]);
    expect(query.get('parent')).toBe('http://127.0.0.1:8080');
    expect(withParent('#/lesson/ccd/3?embed', { parent: null, problem: null })).toBe('#/lesson/ccd/3?embed');
  });
});
