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

// And the check after the test: an undeclared error fails a test whose own
// steps all passed (test.fail: this one must fail, and only the guard can fail it).
test.fail('a test whose page logs an undeclared error fails after its steps', async ({ page, pageErrors }) => {
  await openPage(page);
  await page.evaluate(() => console.error('provoked: not declared'));
  await expect.poll(() => pageErrors.seen.length).toBe(1);
});
