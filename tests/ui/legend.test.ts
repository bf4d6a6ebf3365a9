import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { renderLegend } from '../../src/ui/legend';
import { FakeElement, installFakeDom } from './fake-dom';

describe('renderLegend', () => {
  beforeEach(installFakeDom);
  afterEach(() => vi.unstubAllGlobals());

  it('writes a swatch in the item’s colour then its name, for each item, replacing what was there', () => {
    const host = new FakeElement('div');
    host.append(new FakeElement('p'));
    renderLegend(host as unknown as HTMLElement, [
      { colour: '#ff0000', text: 'effector' },
      { colour: '#00ff00', text: 'target x̃' },
    ]);
    expect(host.children.map((c) => c.tagName)).toEqual(['span', '#text', 'span', '#text']);
    expect(host.children[0].className).toBe('sw');
    expect(host.children[2].getAttribute('style')).toBe('background:#00ff00');
    expect(host.textContent).toBe('effectortarget x̃');
  });

  it('starts a new line before an item that asks for one, and keeps a name as text, not markup', () => {
    const host = new FakeElement('div');
    renderLegend(host as unknown as HTMLElement, [
      { colour: '#111111', text: 'a' },
      { colour: '#222222', text: '<b>band</b>', lineBefore: true },
    ]);
    expect(host.children.map((c) => c.tagName)).toEqual(['span', '#text', 'br', 'span', '#text']);
    expect(host.children[4].textContent).toBe('<b>band</b>');
    expect(host.innerHTML).toBe('');
  });
});
