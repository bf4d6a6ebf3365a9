import { describe, expect, it } from 'vitest';
import { chainPreset } from '../../../src/explain/chains';
import { PlaygroundSession } from '../../../src/views/playground/session';
import { dragStatus, fkStatus, traceStatus } from '../../../src/views/playground/status';

describe('traceStatus', () => {
  it('says the iteration inside the solve and how it ended at the last event', () => {
    const t = new PlaygroundSession(chainPreset('arm2'), 'gn', {}, true, [0.4, 1.3, 0]).recordFrom([20, 40]);
    expect(t.status).toBe('converged');
    const mid = traceStatus(t, t.events[1], 1);
    expect(mid).toContain(`iteration ${t.events[1].iteration} of ${t.iterations}`);
    expect(mid).toContain('<span class="st ">');
    const last = t.events.length - 1;
    expect(traceStatus(t, t.events[last], last)).toContain('<span class="st converged">converged</span>');
  });
});

describe('dragStatus', () => {
  it('gives the live error and the iterations of the frame', () => {
    expect(dragStatus(0.5, 3)).toMatch(/^dragging · <span class="err">error .*0\.5.*<\/span> after 3 iterations$/);
  });
});

describe('fkStatus', () => {
  it('gives the effector position', () => {
    expect(fkStatus([1, 2, 0])).toMatch(/^FK · effector at \(1.*, 2.*, 0.*\)$/);
  });
});
