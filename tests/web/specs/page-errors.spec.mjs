// The guard in helpers.mjs that fails a test whose page logged an error the
// test did not declare: it sees both kinds and lets only declared ones through.
// (That its check runs after every test shows whenever a spec that provokes a
// 422 forgets to declare it: that spec fails.)
import { test, expect, openPage, undeclared } from './helpers.mjs';

test('the page-error guard sees console.error and uncaught exceptions and passes only declared ones', async ({ page, pageErrors, expectPageErrors }) => {
  await openPage(page);
  expect(pageErrors.seen).toEqual([]);
  await page.evaluate(() => {
    console.error('provoked: console.error');
    setTimeout(() => { throw new Error('provoked: uncaught'); });
  });
  const both = ['console.error: provoked: console.error', 'uncaught Error: provoked: uncaught'];
  await expect.poll(() => pageErrors.seen).toEqual(both);
  expect(undeclared(pageErrors)).toEqual(both);
  expectPageErrors(/^console\.error: provoked/);
  expect(undeclared(pageErrors)).toEqual([both[1]]);
  expectPageErrors(/^uncaught Error: provoked/);
  expect(undeclared(pageErrors)).toEqual([]);
});
