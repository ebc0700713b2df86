// problem+json errors placed beside the control their JSON Pointer names.
// A pointer with no control of its own (an unknown field such as
// /objects/0/shinyness, or a component /lights/0/position/3) goes to the
// nearest registered ancestor: the field, else its section.
import { parsePointer, joinPointer } from './scene.js';

export class ErrorSlots {
  constructor() { this.slots = new Map(); this.shown = []; }

  clear() { this.slots.clear(); this.shown = []; }

  register(pointer, slot) { if (pointer !== undefined) this.slots.set(pointer, slot); }

  /** The slot for a pointer: itself or its longest registered prefix. */
  find(pointer) {
    const parts = parsePointer(pointer ?? '');
    for (let n = parts.length; n >= 0; n--) {
      const prefix = joinPointer(parts.slice(0, n));  // re-escaped: a key may hold '/' or '~'
      if (this.slots.has(prefix)) return { pointer: prefix, slot: this.slots.get(prefix) };
    }
    return null;
  }

  /** Shows each error in its slot; returns [{error, slotPointer}] for the summary. */
  show(errors) {
    this.hide();
    const placed = [];
    const bySlot = new Map();
    for (const error of errors) {
      const found = this.find(error.pointer);
      placed.push({ error, slotPointer: found?.pointer ?? null, focus: found?.slot.focus });
      if (!found) continue;
      if (!bySlot.has(found.slot)) bySlot.set(found.slot, []);
      bySlot.get(found.slot).push(error);
    }
    for (const [slot, list] of bySlot) {
      slot.error.textContent = list.map((e) => `${e.pointer || '/'}: ${e.message}`).join('\n');
      slot.error.hidden = false;
      slot.row.classList.add('invalid');
      slot.row.querySelectorAll('input, select, textarea').forEach((el) => el.setAttribute('aria-invalid', 'true'));
      // A collapsed section would hide the message.
      for (let node = slot.row; node; node = node.parentElement?.closest('details')) {
        if (node.tagName === 'DETAILS') node.open = true;
        if (!node.parentElement) break;
      }
      this.shown.push(slot);
    }
    return placed;
  }

  hide() {
    for (const slot of this.shown) {
      slot.error.hidden = true;
      slot.error.textContent = '';
      slot.row.classList.remove('invalid');
      slot.row.querySelectorAll('[aria-invalid]').forEach((el) => el.removeAttribute('aria-invalid'));
    }
    this.shown = [];
  }
}
