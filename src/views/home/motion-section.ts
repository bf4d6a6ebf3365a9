/** The motion view's entry on the home page. */
export function homeSection(host: HTMLElement): void {
  const sec = document.createElement('section');
  sec.className = 'home-section';
  const h = document.createElement('h2');
  h.textContent = 'Motion';
  const p = document.createElement('p');
  p.innerHTML = 'A character walking, made by Kinelab itself: play it, open your own BVH file, drag a hand with IK while the feet stay pinned, and export the result. <a href="#/motion">Open the motion view</a>.';
  sec.append(h, p);
  host.appendChild(sec);
}
