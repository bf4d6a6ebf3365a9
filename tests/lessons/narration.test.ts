import { describe, expect, it } from 'vitest';
import { formatNumber, formatValue } from '../../src/explain/format';
import {
  inspectNarration,
  isAllowedLink,
  isLocalImage,
  narrationToHtml,
  substituteTex,
} from '../../src/explain/markdown';
import type { LiveRef } from '../../src/lessons';

const values = (table: Record<string, unknown>) => (ref: LiveRef) => table[String(ref.path[0])] ?? undefined;

describe('narrationToHtml', () => {
  it('renders Markdown with inline and display maths through KaTeX', () => {
    const html = narrationToHtml('Some **bold** text and $Q_i = Q_{i-1} R_i$.\n\n$$p_{i+1} = p_i + Q_i l_i$$\n');
    expect(html).toContain('<strong>bold</strong>');
    expect(html).toMatch(/<span class="kl-math"><span class="katex">/);
    expect(html).toMatch(/<div class="kl-math kl-math-display"><span class="katex-display">/);
    expect(html).not.toContain('$');
  });

  it('leaves prices, escaped dollars and code alone', () => {
    const html = narrationToHtml('It costs $5 and $6. Escaped \\$x\\$. Code `$a$ {{ b }}`.');
    expect(html).toContain('costs $5 and $6');
    expect(html).toContain('Escaped $x$');
    expect(html).toContain('<code>$a$ {{ b }}</code>');
    expect(html).not.toContain('katex');
  });

  it('fills live values in text and in maths, formatted', () => {
    const v = values({ error: 0.000012346, lambda: 0.5, p: [1, 0.25, 0], accepted: true });
    const html = narrationToHtml(
      'Error {{ error }}, λ = $\\lambda = {{ lambda }}$, p = {{ p }}, {{ accepted }}, {{ missing }}.',
      v,
    );
    expect(html).toContain('<span class="kl-live" data-live="error">1.235×10⁻⁵</span>');
    expect(html).toContain('<span class="kl-live" data-live="p">(1, 0.25, 0)</span>');
    expect(html).toContain('<span class="kl-live" data-live="accepted">yes</span>');
    expect(html).toContain('<span class="kl-live" data-live="missing">—</span>');
    expect(html).toMatch(/class="kl-math kl-live-math" data-tex="\\lambda = \{\{ lambda \}\}" data-display="0"/);
    expect(html).toContain('<mn>0.5</mn>');
  });

  it('leaves TeX braces without spaces alone', () => {
    expect(substituteTex('x_{{i}} + {{ rho }}', () => 0.25)).toBe('x_{{i}} + 0.25');
  });
});

describe('narrationToHtml with hostile input', () => {
  const hostile = [
    '<script>alert(1)</script>',
    '<img src=x onerror=alert(1)>',
    '<iframe src="https://evil.example"></iframe>',
    '[click](javascript:alert(1))',
    '[click](JaVaScRiPt:alert(1))',
    '[click](vbscript:msgbox(1))',
    '[data](data:text/html;base64,PHNjcmlwdD5hbGVydCgxKTwvc2NyaXB0Pg==)',
    '![remote](https://evil.example/track.png)',
    '![protocol-relative](//evil.example/track.png)',
    '![data](data:image/svg+xml;base64,PHN2ZyBvbmxvYWQ9YWxlcnQoMSk+)',
    '$\\href{javascript:alert(1)}{x}$',
    '$\\url{https://evil.example}$',
    '$\\includegraphics{https://evil.example/a.png}$',
    '$\\htmlStyle{background:url(https://evil.example)}{x}$',
    '$$\\htmlData{onclick=alert(1)}{x}$$',
    '{{ <script>alert(1)</script> }}',
    '<a href="https://evil.example" onclick="alert(1)">x</a>',
    '<style>body{background:url(https://evil.example)}</style>',
  ];
  for (const md of hostile) {
    it(`emits nothing executable or remote for ${JSON.stringify(md)}`, () => {
      const html = narrationToHtml(md);
      // Only real tags count: escaped text (&lt;script&gt;) is harmless.
      const tags = html.match(/<[a-z][^>]*>/gi) ?? [];
      for (const tag of tags) {
        expect(tag).not.toMatch(/^<(script|iframe|style|img|object|embed|link|meta)/i);
        expect(tag).not.toMatch(/\son[a-z]+\s*=/i);
        expect(tag).not.toMatch(/(src|href)\s*=\s*"?\s*(javascript|vbscript|data):/i);
        expect(tag).not.toMatch(/(src|href)\s*=\s*"?(https?:)?\/\/evil/i);
        expect(tag).not.toMatch(/style="[^"]*url\(/i);
      }
    });
  }

  it('shows raw HTML as text rather than dropping it', () => {
    expect(narrationToHtml('<b>x</b>')).toContain('&lt;b&gt;x&lt;/b&gt;');
  });

  it('keeps safe links and local images, opening external links safely', () => {
    const html = narrationToHtml(
      '[lecture](https://games-cn.org/games105/) [step](#/lesson/ccd/2) ![arm](img/arm.png)',
    );
    expect(html).toContain(
      '<a href="https://games-cn.org/games105/" rel="noopener noreferrer" target="_blank">lecture</a>',
    );
    expect(html).toContain('<a href="#/lesson/ccd/2">step</a>');
    expect(html).toContain('<img src="img/arm.png" alt="arm">');
  });
});

describe('isAllowedLink', () => {
  it('allows http(s), mailto, relative paths and anchors only', () => {
    for (const ok of ['https://a.b', 'http://a.b', 'mailto:x@y.z', 'a/b.html', '#/lesson/x', './x'])
      expect(isAllowedLink(ok)).toBe(true);
    for (const bad of ['javascript:x', 'data:text/html,x', 'file:///etc/passwd', '//evil.example', 'ftp://x'])
      expect(isAllowedLink(bad)).toBe(false);
  });
  it('allows only relative images', () => {
    expect(isLocalImage('img/a.png')).toBe(true);
    for (const bad of ['https://a/b.png', '//a/b.png', 'data:image/png;base64,AAAA'])
      expect(isLocalImage(bad)).toBe(false);
  });
});

describe('inspectNarration', () => {
  it('finds live values and maths faults with their lines', () => {
    const r = inspectNarration('Line {{ error }}\nand $\\frac{1}{$ here\n\n$$\nx = {{ rho | 2 }}\n$$\n\n`{{ code }}`');
    expect(r.refs).toEqual([
      { text: 'error', line: 0 },
      { text: 'rho | 2', line: 4 },
    ]);
    // The code span's {{ code }} is no live value, but a fault: the page would show it as written.
    expect(r.problems.map((p) => p.line)).toEqual([1, 7]);
    expect(r.problems[0].message).toMatch(/^maths: /);
    expect(r.problems[1].message).toMatch(/inside code/);
  });
});

describe('formatNumber', () => {
  it('gives 4 significant digits, whole numbers whole, and powers of ten for the very small and large', () => {
    expect(formatNumber(0.0213456, 'text')).toBe('0.02135');
    expect(formatNumber(12, 'text')).toBe('12');
    expect(formatNumber(-0.5, 'text')).toBe('−0.5');
    expect(formatNumber(1.5e-7, 'text')).toBe('1.5×10⁻⁷');
    expect(formatNumber(1.5e-7, 'tex')).toBe('1.5\\times10^{-7}');
    expect(formatNumber(2.5e6, 'text')).toBe('2.5×10⁶');
    expect(formatNumber(0, 'text')).toBe('0');
    expect(formatNumber(Infinity, 'text')).toBe('∞');
  });
});

describe('formatValue', () => {
  it('shows degrees, quaternion angles and axes, vectors and matrices', () => {
    expect(formatValue(Math.PI / 4, { filter: 'deg' }, 'text')).toBe('45°');
    const q = [0, 0, Math.sin(Math.PI / 6), Math.cos(Math.PI / 6)];
    expect(formatValue(q, { filter: 'angle' }, 'text')).toBe('60°');
    expect(formatValue(q, { filter: 'axis' }, 'text')).toBe('(0, 0, 1)');
    expect(formatValue([0, 0, 0, 1], { filter: 'axis' }, 'text')).toBe('(0, 0, 0)');
    expect(formatValue([1, 2, 3], {}, 'tex')).toBe('\\begin{pmatrix}1\\\\2\\\\3\\end{pmatrix}');
    expect(
      formatValue(
        [
          [1, 2],
          [3, 4],
        ],
        {},
        'text',
      ),
    ).toBe('[1, 2; 3, 4]');
    expect(formatValue(0.123456, { digits: 2 }, 'text')).toBe('0.12');
    expect(formatValue(undefined, {}, 'text')).toBe('—');
    expect(formatValue('a}b\\c', {}, 'tex')).toBe('\\text{abc}');
  });
});

describe('formatValue of a vector', () => {
  it('shows rounding noise next to the largest entry as 0', () => {
    expect(formatValue([-7.25e-17, 0, 1], {}, 'text')).toBe('(0, 0, 1)');
    expect(formatValue([1e-14, 2e-14, 0], {}, 'text')).toBe('(1×10⁻¹⁴, 2×10⁻¹⁴, 0)');
  });

  it('writes a row in inline maths and a column in display maths', () => {
    expect(formatValue([1, -2, 0.5], {}, 'tex', true)).toBe('(1, -2, 0.5)');
    expect(formatValue([1, -2, 0.5], {}, 'tex', false)).toBe('\\begin{pmatrix}1\\\\-2\\\\0.5\\end{pmatrix}');
    expect(substituteTex('a = {{ a }}', () => [0, 0, 1], false)).toBe('a = (0, 0, 1)');
    expect(substituteTex('a = {{ a }}', () => [0, 0, 1], true)).toBe('a = \\begin{pmatrix}0\\\\0\\\\1\\end{pmatrix}');
  });
});

describe('formatValue of a matrix', () => {
  it('shows entries below 1e-12 of the largest entry as 0, and inline as a small matrix', () => {
    const J = [
      [-1.5, 3.331e-16],
      [0.5, 1],
    ];
    expect(formatValue(J, {}, 'text')).toBe('[−1.5, 0; 0.5, 1]');
    expect(formatValue(J, {}, 'tex')).toBe('\\begin{bmatrix}-1.5&0\\\\0.5&1\\end{bmatrix}');
    expect(formatValue(J, {}, 'tex', true)).toBe(
      '\\left[\\begin{smallmatrix}-1.5&0\\\\0.5&1\\end{smallmatrix}\\right]',
    );
    // A small matrix as a whole keeps its entries: the threshold is relative to its own scale.
    expect(
      formatValue(
        [
          [1e-14, 0],
          [0, 2e-14],
        ],
        {},
        'text',
      ),
    ).toBe('[1×10⁻¹⁴, 0; 0, 2×10⁻¹⁴]');
  });
});

describe('inspectNarration of code', () => {
  it('reports a live value inside a code span or block, with its line', () => {
    const r = inspectNarration('Fine {{ error }}.\n\nThe pass is at `{{ name }}` now.\n\n```\n{{ x }}\n```\n');
    expect(r.problems.map((p) => p.line)).toEqual([2, 4]);
    expect(r.problems[0].message).toMatch(/live value \{\{ name \}\} inside code/);
    expect(inspectNarration('Code `x_{i}` and `a {{b}}`? no: `{{b}}` is one too.').problems).toHaveLength(2);
  });
});

describe('inspectNarration of a table', () => {
  it('reports a live value that a | in a table cell split apart', () => {
    const r = inspectNarration('| a | b |\n|---|---|\n| x | {{ rate | 3 }} |\n');
    expect(r.problems).toHaveLength(1);
    expect(r.problems[0].line).toBe(2);
    expect(r.problems[0].message).toMatch(/table/);
    expect(inspectNarration('| a | b |\n|---|---|\n| x | {{ rate }} |\n').problems).toEqual([]);
  });
});

describe('narrationToHtml with a vector in inline maths', () => {
  it('keeps the vector on the line as a row', () => {
    const html = narrationToHtml('so the axis is $a = {{ axis }}$ here.', values({ axis: [0, 0, 1] }));
    expect(html).not.toContain('pmatrix');
    expect(html).toMatch(/<mo[^>]*>\(<\/mo><mn>0<\/mn>/);
  });
});
