// Messages shown on the page, over the canvas: load failures, shader errors, notices.
// Errors are also kept in a list (window.lab.errors) so tests and the grader read what the
// student saw, word for word. Warnings gather in one line that opens into their list, so however
// many there are they stay in the corner, off the mesh.

export function createMessages(container, { dismissLabel = 'Close', warningsLabel = (n) => `${n} warnings` } = {}) {
  const box = document.createElement('div');
  box.className = 'lab-messages';
  box.setAttribute('role', 'status');
  box.setAttribute('aria-live', 'polite');
  container.appendChild(box);
  const errors = [];
  const warnings = document.createElement('details');
  warnings.className = 'lab-message lab-warnings';
  const summary = document.createElement('summary');
  const list = document.createElement('div');
  warnings.append(summary, list);

  /** The warnings' line: how many, and the first, cut to the line's width. */
  function updateWarnings() {
    const items = [...list.children];
    if (items.length === 0) return warnings.remove();
    summary.replaceChildren(
      warningsLabel(items.length),
      ' ',
      Object.assign(document.createElement('span'), { textContent: items[0].textContent.replace(/×$/, '') }),
    );
    if (!warnings.isConnected) box.append(warnings);
    return undefined;
  }

  /**
   * Shows one message. kind: 'error' (kept in `errors`), 'notice' (fades after a while) or
   * 'info'. `detail` is preformatted text shown under it (a shader log, say). Returns the
   * element, so a caller can remove it when the problem goes away.
   */
  function show(text, { kind = 'notice', detail = '', group = '' } = {}) {
    const item = document.createElement('div');
    item.className = `lab-message lab-${kind}`;
    item.dataset.group = group;
    const line = document.createElement('span');
    line.textContent = text;
    item.appendChild(line);
    if (detail) {
      const pre = document.createElement('pre');
      pre.textContent = detail;
      item.appendChild(pre);
    }
    const close = document.createElement('button');
    close.type = 'button';
    close.className = 'lab-close';
    close.textContent = '×';
    close.title = dismissLabel;
    close.setAttribute('aria-label', dismissLabel);
    close.addEventListener('click', () => {
      item.remove();
      updateWarnings();
    });
    item.appendChild(close);
    if (kind === 'warning') {
      list.appendChild(item);
      updateWarnings();
    } else box.appendChild(item);
    if (kind === 'error') {
      item.errorText = detail ? `${text}\n${detail}` : text;
      errors.push(item.errorText);
      console.warn(text, detail);
    }
    if (kind === 'notice') setTimeout(() => item.remove(), 12000);
    return item;
  }

  /** Removes the messages of one group (e.g. 'shader' after a reload) and their errors. */
  function clear(group) {
    for (const item of [...box.children, ...list.children]) {
      if (item.dataset.group !== group) continue;
      const at = errors.indexOf(item.errorText);
      if (at >= 0) errors.splice(at, 1);
      item.remove();
    }
    updateWarnings();
  }

  /** Removes one message that show() returned. */
  function remove(item) {
    item.remove();
    updateWarnings();
  }

  return { show, clear, remove, errors, element: box };
}
