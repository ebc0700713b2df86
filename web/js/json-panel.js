// The scene JSON panel: the exact JSON sent (pretty-printed here; the same
// value is sent), editable, loadable from a file, downloadable, and as a curl
// command that renders the same image.
import { h, button, uid } from './widgets.js';
import { plural } from './words.js';

/** A POSIX shell single-quoted string. */
const shellQuote = (text) => `'${text.replace(/'/g, `'\\''`)}'`;

function curlCommand(origin, body) {
  return `curl -sS -X POST ${shellQuote(origin + '/v1/render')} -H 'Content-Type: application/json' --data-binary ${shellQuote(body)} -o scene.png`;
}

export class JsonPanel {
  /** @param app {sceneText(): string, applyText(text): string|null (an error message), origin} */
  constructor(root, app) {
    this.root = root;
    this.app = app;
    this.dirty = false;
    this.awaiting = null;  // the body applied here, until the server has answered it
    const areaId = uid();
    this.area = h('textarea.scene-json', { id: areaId, spellcheck: false, rows: 18, 'aria-describedby': `${areaId}-status` });
    this.status = h('p.json-status', { id: `${areaId}-status`, role: 'status' });
    this.file = h('input', { type: 'file', accept: 'application/json,.json', id: uid(), class: 'visually-hidden' });
    this.curl = h('textarea.curl', { readOnly: true, rows: 3, id: uid(), 'aria-label': 'curl command', hidden: true });
    this.apply = button('Apply', () => this.applyEdits(), { title: 'Ctrl+Enter' });
    this.revert = button('Revert', () => { this.dirty = false; this.refresh(); this.setStatus(''); });
    this.area.addEventListener('input', () => { this.dirty = true; this.setStatus('Edited: Apply (Ctrl+Enter) to render it.'); });
    this.area.addEventListener('keydown', (e) => { if (e.key === 'Enter' && (e.ctrlKey || e.metaKey)) { e.preventDefault(); this.applyEdits(); } });
    this.file.addEventListener('change', () => this.loadFile());
    root.append(
      h('label', { for: areaId }, 'The scene sent to POST /v1/render'),
      this.area, this.status,
      h('div.button-row', {}, this.apply, this.revert,
        h('label.button-like', { for: this.file.id, tabIndex: 0,
          onkeydown: (e) => { if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); this.file.click(); } } }, 'Load file…'),
        this.file,
        button('Download', () => this.download()),
        button('Copy as curl', () => this.copyCurl())),
      this.curl);
  }

  setStatus(text, isError = false) {
    this.status.textContent = text;
    this.status.classList.toggle('error', isError);
  }

  /** Shows the current scene unless the user is editing it. */
  refresh() {
    if (this.dirty) return;
    this.area.value = this.app.sceneText();
    if (!this.curl.hidden) this.curl.value = curlCommand(this.app.origin, this.app.bodyText());
  }

  /** Sends the text; "Applied." waits for the server's answer (rendered()). */
  applyEdits() {
    const error = this.app.applyText(this.area.value);
    if (error) { this.setStatus(error, true); return; }
    this.dirty = false;
    this.awaiting = this.app.bodyText();
    this.setStatus('Sent: waiting for the server…');
    this.refresh();
  }

  /**
   * The server's answer for `body` (problem null: an image). Only the answer
   * for the applied scene says "Applied." or why not; once the scene was
   * edited again, an answer for it no longer comes, and the status clears.
   */
  rendered(body, problem) {
    if (this.awaiting === null) return;
    if (body !== this.awaiting) {
      if (this.app.bodyText() !== this.awaiting) { this.awaiting = null; this.setStatus(''); }
      return;  // an answer to an older request
    }
    this.awaiting = null;
    if (!problem) { this.setStatus('Applied.'); return; }
    const errors = problem.errors?.length ?? 0;
    this.setStatus(`Not applied: ${problem.detail ?? problem.title ?? 'the server refused this scene'}`
      + (errors ? ` (${plural(errors, 'error')}, shown beside the controls; the image shows the last valid scene)` : ''), true);
  }

  async loadFile() {
    const file = this.file.files?.[0];
    if (!file) return;
    this.area.value = await file.text();
    this.file.value = '';
    this.applyEdits();
  }

  download() {
    const link = h('a', { href: URL.createObjectURL(new Blob([this.app.sceneText()], { type: 'application/json' })), download: 'scene.json' });
    document.body.append(link);
    link.click();
    link.remove();
    setTimeout(() => URL.revokeObjectURL(link.href), 1000);
  }

  async copyCurl() {
    const command = curlCommand(this.app.origin, this.app.bodyText());
    this.curl.hidden = false;
    this.curl.value = command;
    try {
      await navigator.clipboard.writeText(command);
      this.setStatus('curl command copied to the clipboard.');
    } catch {
      this.curl.select();
      this.setStatus('Select and copy the curl command below.');
    }
  }

  /**
   * A malformed_json answer, shown where the JSON was edited. The page only
   * sends what JSON.parse took, but an escaped lone surrogate ("\ud800") passes
   * JSON.parse and JSON.stringify and is refused by the server's parser. (Its
   * line and column count in the compact body sent, not in this pretty text.)
   */
  showSyntaxError(problem) {
    this.setStatus(problem.detail ?? 'Malformed JSON', true);
  }
}
