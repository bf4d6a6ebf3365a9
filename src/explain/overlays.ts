/**
 * The overlays' one vocabulary: the names lesson files use (src/lessons/schema.ts's
 * OVERLAYS). The playground offers eight of them; its link keeps two short words of its
 * own (show=hinges, show=ellipsoid), because links in slides already use them, and reads
 * the lesson names as well.
 */
import { t } from '../i18n';
import type { OVERLAYS } from '../lessons/schema';

/** An overlay, by the name a lesson file uses. */
export type OverlayName = (typeof OVERLAYS)[number];

/** The overlays the playground offers, in its menu's order. */
export const PLAYGROUND_OVERLAYS = [
  'frames',
  'hinge-axes',
  'workspace',
  'jacobian',
  'residual',
  'ghost',
  'manipulability',
  'labels',
] as const satisfies readonly OverlayName[];
export type PlaygroundOverlay = (typeof PLAYGROUND_OVERLAYS)[number];

/** What the playground shows when its link does not say. */
export const DEFAULT_PLAYGROUND_OVERLAYS: readonly PlaygroundOverlay[] = [
  'hinge-axes',
  'jacobian',
  'residual',
  'ghost',
  'labels',
];

/** The playground link's word for each overlay (show=…). */
const LINK_WORDS: Readonly<Record<PlaygroundOverlay, string>> = {
  frames: 'frames',
  'hinge-axes': 'hinges',
  workspace: 'workspace',
  jacobian: 'jacobian',
  residual: 'residual',
  ghost: 'ghost',
  manipulability: 'ellipsoid',
  labels: 'labels',
};

/** The playground menu's label for each overlay, read at look-up so it follows the page's language. */
export const OVERLAY_LABELS: Readonly<Record<PlaygroundOverlay, string>> = Object.defineProperties(
  {} as Record<PlaygroundOverlay, string>,
  Object.fromEntries(PLAYGROUND_OVERLAYS.map((o) => [o, { get: () => t().playground.overlays[o], enumerable: true }])),
);

export const linkWordOf = (o: PlaygroundOverlay): string => LINK_WORDS[o];

/** The overlay a link word (or a lesson's name for it) stands for; undefined if none. */
export function overlayOfLinkWord(word: string): PlaygroundOverlay | undefined {
  return PLAYGROUND_OVERLAYS.find((o) => LINK_WORDS[o] === word || o === word);
}
