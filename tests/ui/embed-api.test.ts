/**
 * EmbedApi against stand-ins for window, location and document: every post it makes
 * is recorded with its target origin, so that "never '*'" is checked on each one.
 */
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { EmbedApi, type EmbedState } from '../../src/ui/embed/api';

const OWN = 'https://kinelab.example';
const DECK = 'https://deck.example';

interface Post {
  readonly to: string;
  readonly message: { type: string; message?: string; step?: number };
  readonly target: string;
}

let posts: Post[];
let listener: ((e: Partial<MessageEvent>) => void) | null;
let warnings: string[];

/** A window named `name` that records what is posted to it. */
const recorder = (name: string) => ({
  postMessage: (message: Post['message'], target: string) => posts.push({ to: name, message, target }),
});

function install(hash: string, framer: string | undefined): { parent: ReturnType<typeof recorder> } {
  const parent = recorder('parent');
  const self = {
    ...recorder('self'),
    parent,
    addEventListener: (_t: string, l: typeof listener) => {
      listener = l;
    },
    removeEventListener: () => {},
  };
  vi.stubGlobal('window', self);
  const ancestorOrigins = framer === undefined ? undefined : [framer];
  vi.stubGlobal('location', { origin: OWN, hash, search: '', ancestorOrigins });
  const body = { appendChild: <T>(x: T) => x };
  vi.stubGlobal('document', {
    documentElement: { classList: { add: () => {}, remove: () => {} } },
    body,
    createElement: () => ({ setAttribute: () => {}, remove: () => {}, textContent: '', className: '' }),
  });
  vi.spyOn(console, 'warn').mockImplementation((m: string) => {
    warnings.push(m);
  });
  return { parent };
}

const state: EmbedState = {
  lesson: 'ccd',
  step: 2,
  id: 'first-joint',
  title: 'First joint',
  count: 10,
  t: 1,
  events: 9,
  playing: false,
};
function api() {
  const calls: string[] = [];
  const e = new EmbedApi({
    state: () => state,
    go: (s) => {
      calls.push(`go ${s}`);
      return null;
    },
    play: () => calls.push('play'),
    pause: () => calls.push('pause'),
  });
  return { e, calls };
}

beforeEach(() => {
  posts = [];
  listener = null;
  warnings = [];
});
afterEach(() => {
  vi.unstubAllGlobals();
  vi.restoreAllMocks();
});

describe('EmbedApi', () => {
  it('does obey and answer the parent= origin only, posting to that origin', () => {
    install('#/lesson/ccd/2?embed&parent=https://deck.example', DECK);
    const { e, calls } = api();
    e.report('ready');
    const deck = recorder('deck');
    listener!({ data: { type: 'kinelab:goto', step: 3 }, origin: DECK, source: deck as unknown as Window });
    listener!({ data: { type: 'kinelab:get' }, origin: DECK, source: deck as unknown as Window });
    listener!({ data: { type: 'kinelab:jump' }, origin: DECK, source: deck as unknown as Window });
    listener!({ data: { type: 'kinelab:play' }, origin: 'https://evil.example', source: deck as unknown as Window });
    expect(calls).toEqual(['go 3']);
    expect(posts.map((p) => [p.to, p.message.type, p.target])).toEqual([
      ['parent', 'kinelab:ready', DECK],
      ['deck', 'kinelab:state', DECK],
      ['deck', 'kinelab:error', DECK],
    ]);
    expect(warnings).toEqual([
      expect.stringMatching(/evil\.example sent it a message.*add &parent=https:\/\/evil\.example/),
    ]);
    expect(e.link('#/lesson/ccd/3?embed')).toBe('#/lesson/ccd/3?embed&parent=https://deck.example');
  });

  it('does trust its own origin by default, and tell a framing page of another origin nothing', () => {
    install('#/lesson/ccd/2?embed', DECK);
    const { e, calls } = api();
    e.report('ready');
    listener!({ data: { type: 'kinelab:get' }, origin: DECK, source: recorder('deck') as unknown as Window });
    expect(posts).toEqual([]);
    expect(calls).toEqual([]);
    install('#/lesson/ccd/2?embed', OWN);
    const own = api();
    own.e.report('step');
    listener!({ data: { type: 'kinelab:pause' }, origin: OWN, source: recorder('own') as unknown as Window });
    expect(own.calls).toEqual(['pause']);
    expect(posts.map((p) => [p.to, p.target])).toEqual([['parent', OWN]]);
  });

  it('does post to the trusted origin where the browser does not name the framing page, never to "*"', () => {
    install('#/lesson/ccd/2?embed&parent=https://deck.example', undefined);
    api().e.report('ready');
    expect(posts.map((p) => [p.to, p.message.type, p.target])).toEqual([['parent', 'kinelab:ready', DECK]]);
  });

  it('does fall back to its own origin when parent= is not an origin, and say so', () => {
    install('#/lesson/ccd/2?embed&parent=https://deck.example/talk', DECK);
    const { e } = api();
    e.report('ready');
    expect(posts).toEqual([]);
    expect(e.link('#/x?embed')).toBe('#/x?embed');
  });
});
