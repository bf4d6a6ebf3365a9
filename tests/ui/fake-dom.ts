/**
 * Just enough of the DOM for the page code that builds elements and wires events
 * (the θ-space panel and its host) to run in Node: elements hold attributes,
 * children, listeners and text, canvases have no 2D context (the panel then skips
 * its pixels) and the ResizeObserver never fires. Layout is not modelled: every
 * box is 0 × 0. Install it around a test with installFakeDom() / vi.unstubAllGlobals().
 */
import { vi } from 'vitest';

type Listener = (e: { type: string; target: FakeElement }) => void;

export class FakeElement {
  readonly children: FakeElement[] = [];
  parent: FakeElement | null = null;
  className = '';
  hidden = false;
  value = '';
  disabled = false;
  innerHTML = '';
  readonly dataset: Record<string, string> = {};
  readonly style: Record<string, unknown> & { setProperty(k: string, v: string): void } = {
    setProperty(k: string, v: string) {
      (this as Record<string, unknown>)[k] = v;
    },
  };
  readonly classList = {
    toggle: (c: string, on?: boolean) => {
      const has = this.classes().includes(c);
      if (on ?? !has) {
        if (!has) this.className = `${this.className} ${c}`.trim();
      } else
        this.className = this.classes()
          .filter((x) => x !== c)
          .join(' ');
    },
    contains: (c: string) => this.classes().includes(c),
  };
  private readonly attributes = new Map<string, string>();
  private readonly listeners = new Map<string, Listener[]>();
  private text = '';
  width = 0;
  height = 0;

  constructor(readonly tagName: string) {}

  private classes(): string[] {
    return this.className.split(/\s+/).filter(Boolean);
  }

  get textContent(): string {
    return this.text + this.children.map((c) => c.textContent).join('');
  }
  set textContent(t: string) {
    this.text = t;
    this.replaceChildren();
  }

  setAttribute(k: string, v: string): void {
    this.attributes.set(k, String(v));
  }
  getAttribute(k: string): string | null {
    return this.attributes.get(k) ?? null;
  }
  removeAttribute(k: string): void {
    this.attributes.delete(k);
  }

  append(...nodes: FakeElement[]): void {
    for (const n of nodes) this.appendChild(n);
  }
  appendChild(n: FakeElement): FakeElement {
    n.remove();
    n.parent = this;
    this.children.push(n);
    return n;
  }
  replaceChildren(...nodes: FakeElement[]): void {
    for (const c of this.children) c.parent = null;
    this.children.length = 0;
    this.append(...nodes);
  }
  remove(): void {
    if (!this.parent) return;
    const s = this.parent.children;
    s.splice(s.indexOf(this), 1);
    this.parent = null;
  }

  addEventListener(type: string, l: Listener): void {
    this.listeners.set(type, [...(this.listeners.get(type) ?? []), l]);
  }
  removeEventListener(type: string, l: Listener): void {
    this.listeners.set(
      type,
      (this.listeners.get(type) ?? []).filter((x) => x !== l),
    );
  }
  /** Calls the listeners of `type` (no bubbling). */
  dispatch(type: string): void {
    for (const l of this.listeners.get(type) ?? []) l({ type, target: this });
  }

  getContext(): null {
    return null;
  }
  getBoundingClientRect() {
    return { left: 0, top: 0, width: 0, height: 0, right: 0, bottom: 0, x: 0, y: 0 };
  }

  /** Descendants matching a tag name ('select') or one class ('.theta-space'), in document order. */
  querySelectorAll(selector: string): FakeElement[] {
    const match = selector.startsWith('.')
      ? (e: FakeElement) => e.classList.contains(selector.slice(1))
      : (e: FakeElement) => e.tagName === selector;
    const out: FakeElement[] = [];
    const walk = (e: FakeElement) => {
      for (const c of e.children) {
        if (match(c)) out.push(c);
        walk(c);
      }
    };
    walk(this);
    return out;
  }
  querySelector(selector: string): FakeElement | null {
    return this.querySelectorAll(selector)[0] ?? null;
  }
}

/** Stubs `document` and `ResizeObserver` with the fakes above. */
export function installFakeDom(): void {
  vi.stubGlobal('document', {
    createElement: (tag: string) => new FakeElement(tag),
    createElementNS: (_ns: string, tag: string) => new FakeElement(tag),
    createTextNode: (text: string) => Object.assign(new FakeElement('#text'), { textContent: text }),
  });
  vi.stubGlobal(
    'ResizeObserver',
    class {
      observe() {}
      unobserve() {}
      disconnect() {}
    },
  );
}
