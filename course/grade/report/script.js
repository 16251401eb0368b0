// The few lines of script report.html carries inline (it must work offline, opened from disk):
// sorting the class table by a header's button (a click, or Enter / Space on the focused
// button), filtering its rows by text, and the enlarged view of a scene's images in a <dialog>
// (Escape or the close button ends it). Written as one function so it is linted as code, then
// inlined as its source text.

function reportScript() {
  const table = document.getElementById('class-table');
  const body = table.tBodies[0];
  const shown = document.getElementById('shown');
  const value = (tr, i, type) => {
    const v = tr.cells[i].dataset.v;
    return type === 'num' ? Number(v) : v.toLowerCase();
  };
  table.querySelectorAll('thead button').forEach((button, i) => {
    button.addEventListener('click', () => {
      const th = button.parentElement;
      const order = th.getAttribute('aria-sort') === 'ascending' ? 'descending' : 'ascending';
      table.querySelectorAll('thead th').forEach((h) => h.setAttribute('aria-sort', 'none'));
      th.setAttribute('aria-sort', order);
      const sign = order === 'ascending' ? 1 : -1;
      const type = button.dataset.type;
      const rows = [...body.rows].sort((a, b) => {
        const [x, y] = [value(a, i, type), value(b, i, type)];
        return sign * (x < y ? -1 : x > y ? 1 : 0);
      });
      body.append(...rows);
    });
  });
  const filter = document.getElementById('filter');
  filter.addEventListener('input', () => {
    const words = filter.value.toLowerCase().split(/\s+/).filter(Boolean);
    let n = 0;
    for (const tr of body.rows) {
      const text = tr.textContent.toLowerCase();
      tr.hidden = !words.every((w) => text.includes(w));
      if (!tr.hidden) n++;
    }
    shown.textContent = shown.dataset.template.replace('{n}', n).replace('{of}', body.rows.length);
  });
  const dialog = document.getElementById('zoom');
  // One listener for every scene's button: the page may hold thousands.
  document.addEventListener('click', (event) => {
    const button = event.target.closest('button.zoom');
    if (!button) return;
    dialog.querySelector('h2').textContent = button.dataset.title;
    const captions = JSON.parse(dialog.dataset.captions);
    const figures = button.dataset.img.split(' ').map((token, i) => {
      const [src, caption] = [token === '-' ? null : token, captions[i]];
      const figure = document.createElement('figure');
      const body = src ? Object.assign(document.createElement('img'), { src, alt: caption }) : document.createElement('div');
      if (!src) body.className = 'missing';
      figure.append(body, Object.assign(document.createElement('figcaption'), { textContent: caption }));
      return figure;
    });
    dialog.querySelector('.big').replaceChildren(...figures);
    dialog.showModal();
  });
  dialog.querySelector('.close').addEventListener('click', () => dialog.close());
  dialog.addEventListener('click', (event) => {
    if (event.target === dialog) dialog.close();
  });
}

/** The script as the text of an inline <script>. */
export const REPORT_SCRIPT = `(${reportScript.toString()})();`;
