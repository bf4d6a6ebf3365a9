/**
 * A figure's legend: a swatch and a name for each colour the figure shows. Which items
 * a view lists is its own (views/<route>/legend.ts); drawing them is shared here.
 */

/** One swatch of a legend. */
export interface LegendItem {
  /** The swatch's CSS colour. */
  readonly colour: string;
  /** Its name, plain text. */
  readonly text: string;
  /** Starts a new line (a second group, e.g. the workspace's bands). */
  readonly lineBefore?: boolean;
}

/** The items as swatches in `host` (a `.legend` element); what was there before is replaced. */
export function renderLegend(host: HTMLElement, items: readonly LegendItem[]): void {
  const nodes: Node[] = [];
  for (const i of items) {
    if (i.lineBefore) nodes.push(document.createElement('br'));
    const sw = document.createElement('span');
    sw.className = 'sw';
    sw.setAttribute('style', `background:${i.colour}`);
    // A text node, not markup: a contestant's name from a lesson file stays text.
    nodes.push(sw, document.createTextNode(i.text));
  }
  host.replaceChildren(...nodes);
}
