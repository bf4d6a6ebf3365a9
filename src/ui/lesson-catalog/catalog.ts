/**
 * The lessons as a list of links, each with its title, its one-line summary and a
 * thumbnail of its first step. A lesson that cannot be read is listed with its first
 * fault (file:line: field: message) and still links to its page, which shows them all.
 *
 *   renderLessonCatalog(host)    // appends a <section class="lesson-catalog"> to host
 */
import { formatIssue } from '../../lessons';
import { lessonLibrary } from './library';
import { loaderFor, prepareBvh } from './run-step';
import { thumbnailSvg } from './thumbnail';
import './catalog.css';
import { t } from '../../i18n';

export function renderLessonCatalog(host: HTMLElement): HTMLElement {
  const list = document.createElement('ol');
  list.className = 'lesson-catalog';
  const w = t().lesson;
  list.setAttribute('aria-label', w.listLabel);
  for (const entry of lessonLibrary().entries) {
    const li = document.createElement('li');
    const a = document.createElement('a');
    a.className = 'lesson-card';
    a.href = `#/lesson/${encodeURIComponent(entry.id)}`;
    a.dataset.lesson = entry.id;
    const lesson = entry.lesson;
    const thumb = document.createElement('div');
    thumb.className = 'thumb';
    thumb.setAttribute('aria-hidden', 'true');
    const first = lesson?.steps[0];
    const svg = first ? thumbnailSvg(first, lesson!.meta.title) : null;
    if (svg) thumb.innerHTML = svg;
    else thumb.classList.add('none');
    // A BVH file next to the lesson is fetched first; the card is drawn meanwhile.
    if (!svg && first?.state.scene?.bvh?.file) {
      void prepareBvh(entry.file, first.state).then(
        () => {
          const late = thumbnailSvg(first, lesson!.meta.title, loaderFor(entry.file));
          if (late) {
            thumb.innerHTML = late;
            thumb.classList.remove('none');
          }
        },
        () => undefined,
      );
    }
    const text = document.createElement('div');
    text.className = 'text';
    const h = document.createElement('h3');
    const p = document.createElement('p');
    if (lesson) {
      h.textContent = `${lesson.meta.order}. ${lesson.meta.title}`;
      p.textContent = lesson.meta.summary;
      const meta = document.createElement('span');
      meta.className = 'meta';
      meta.textContent = w.stepCount(String(lesson.steps.length));
      text.append(h, p, meta);
    } else {
      h.textContent = entry.file;
      p.textContent = w.cannotReadShort;
      text.append(h, p);
    }
    if (entry.issues.length > 0) {
      a.classList.add('faulty');
      const f = document.createElement('code');
      f.className = 'fault';
      f.textContent =
        formatIssue(entry.issues[0]) + (entry.issues.length > 1 ? w.andMore(String(entry.issues.length - 1)) : '');
      text.appendChild(f);
    }
    a.append(thumb, text);
    li.appendChild(a);
    list.appendChild(li);
  }
  host.appendChild(list);
  return list;
}
