// Counts in words: "1 step", "2 steps", "1,024 triangles". Every count the
// page shows goes through here, so none reads "1 steps".

/** `n` and the noun, singular for exactly 1; `many` when the plural is not noun + "s". */
export function plural(n, noun, many = `${noun}s`) {
  return `${Number(n).toLocaleString('en')} ${n === 1 ? noun : many}`;
}
