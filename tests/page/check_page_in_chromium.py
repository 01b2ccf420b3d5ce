#!/usr/bin/env python3
"""Checks a leaderboard page in headless Chromium, as a reader would use it:

  check_page_in_chromium.py PAGE.html [--screenshot OUT.png]
  check_page_in_chromium.py --from-run DIR [--screenshot OUT.png]   (a scratch copy of DIR
      gets a fresh page from scripts/leaderboard_page.py, which is then checked)
  check_page_in_chromium.py --if-present PAGE.html   (skipped when PAGE.html does not exist)

The page must load with no console error (no exception, no console.error, no resource that
fails to load, figures included); a click on a numeric column header must sort its table
ascending, a second click descending, a click on the configuration header by name; a
configuration must show its full parameters on hover (title) and on expansion; the "every
column" switch must reveal the hidden columns; and a screenshot must hold content (not one
blank colour). Exit status 0 passed, 1 failed, 77 skipped (no chromium or python3-websocket:
the line printed says which).
"""

import argparse
import io
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.abspath(os.path.join(HERE, "..", ".."))
PAGE_SCRIPT = os.path.join(SOURCE_DIR, "scripts", "leaderboard_page.py")
SKIP = 77

sys.path.insert(0, HERE)
from headless_chromium import BrowserError, HeadlessChromium, find_chromium  # noqa: E402


class CheckFailed(Exception):
    pass


def require(condition, message):
    if not condition:
        raise CheckFailed(message)


# A numeric column header of some table whose current order is not already ascending (so a
# sort has work to do), visible, with at least three distinct values; and its table's id.
FIND_UNSORTED_COLUMN = r"""
(() => {
  const boards = Array.from(document.querySelectorAll('table.board'));
  for (const table of boards) {
    const headers = Array.from(table.tHead.rows[0].cells);
    for (let i = 0; i < headers.length; ++i) {
      const th = headers[i];
      if (th.dataset.type !== 'num' || th.offsetParent === null) continue;
      const values = Array.from(table.tBodies[0].rows).map(r => r.cells[i].dataset.v)
                          .filter(v => v !== undefined && v !== '').map(Number);
      if (new Set(values).size < 3) continue;
      if (values.some((v, k) => k > 0 && values[k - 1] > v))
        return {table: table.id, column: th.dataset.col};
    }
  }
  return null;
})()
"""


def header_center(browser, table_id, column):
    """Scrolls the header into view; its centre in viewport CSS pixels."""
    return browser.evaluate(f"""(() => {{
      const th = document.getElementById({table_id!r}).querySelector('th[data-col="{column}"]');
      th.scrollIntoView({{block: 'center'}});
      const r = th.getBoundingClientRect();
      return [r.left + r.width / 2, r.top + r.height / 2];
    }})()""")


def column_state(browser, table_id, column):
    """(aria-sort of the header, the column's sort values in row order, null for empty)."""
    return browser.evaluate(f"""(() => {{
      const table = document.getElementById({table_id!r});
      const th = table.querySelector('th[data-col="{column}"]');
      const i = Array.from(th.parentNode.cells).indexOf(th);
      const values = Array.from(table.tBodies[0].rows).map(r =>
          r.cells[i].hasAttribute('data-v') && r.cells[i].dataset.v !== ''
            ? r.cells[i].dataset.v : null);
      return [th.getAttribute('aria-sort'), values];
    }})()""")


def check_order(values, numeric, descending, what):
    present = [v for v in values if v is not None]
    require(all(v is None for v in values[len(present):]),
            f"{what}: empty cells are not last: {values}")
    keys = [float(v) for v in present] if numeric else [v.lower() for v in present]
    expected = sorted(keys, reverse=descending)
    require(keys == expected, f"{what}: not sorted {'descending' if descending else 'ascending'}:"
                              f" {present}")


def click_header(browser, table_id, column):
    x, y = header_center(browser, table_id, column)
    browser.click(x, y)


def check_sorting(browser):
    found = browser.evaluate(FIND_UNSORTED_COLUMN)
    require(found is not None, "no table has a numeric column that is not already in order, so "
                               "sorting cannot be checked")
    table_id, column = found["table"], found["column"]
    _, before = column_state(browser, table_id, column)
    click_header(browser, table_id, column)
    state, after = column_state(browser, table_id, column)
    require(state == "ascending", f"{table_id} {column}: aria-sort after one click is {state!r}")
    require(after != before, f"{table_id} {column}: a click did not change the row order")
    check_order(after, True, False, f"{table_id} {column} after one click")
    click_header(browser, table_id, column)
    state, again = column_state(browser, table_id, column)
    require(state == "descending", f"{table_id} {column}: aria-sort after two clicks is {state!r}")
    check_order(again, True, True, f"{table_id} {column} after two clicks")
    click_header(browser, table_id, "configuration")
    state, names = column_state(browser, table_id, "configuration")
    require(state == "ascending", f"{table_id} configuration: aria-sort is {state!r}")
    check_order(names, False, False, f"{table_id} configuration after a click")
    print(f"check_page: sorting: {table_id} by {column} ascending then descending "
          f"({len(after)} rows), then by configuration: ok")


def check_parameters(browser):
    title, opened, items = browser.evaluate(r"""(() => {
      const cell = Array.from(document.querySelectorAll('td.config'))
                        .find(c => c.querySelector('details'));
      if (!cell) return [null, null, 0];
      cell.scrollIntoView({block: 'center'});
      const summary = cell.querySelector('summary');
      const r = summary.getBoundingClientRect();
      window.__estbench_click = [r.left + 5, r.top + r.height / 2];
      return [cell.title, cell.querySelector('details').open, cell.querySelectorAll('li').length];
    })()""")
    require(title is not None, "no configuration cell lists parameters")
    require("=" in title, f"a configuration's hover text lacks its parameters: {title!r}")
    require(not opened, "a configuration's parameter list is open before any click")
    x, y = browser.evaluate("window.__estbench_click")
    browser.click(x, y)
    opened, visible = browser.evaluate(r"""(() => {
      const cell = Array.from(document.querySelectorAll('td.config'))
                        .find(c => c.querySelector('details'));
      const li = cell.querySelector('li');
      return [cell.querySelector('details').open, li.getBoundingClientRect().height > 0];
    })()""")
    require(opened and visible, "a click on a configuration did not show its parameter list")
    print(f"check_page: parameters: hover text {title!r}, {items} listed on a click: ok")


def check_every_column(browser):
    hidden_before = browser.evaluate(
        "Array.from(document.querySelectorAll('th.extra')).filter(t => t.offsetParent === null).length")
    total = browser.evaluate("document.querySelectorAll('th.extra').length")
    if total == 0:
        print("check_page: every column: the tables have no hidden columns")
        return
    require(hidden_before == total, f"{total - hidden_before} of {total} extra columns are shown "
                                    "before the switch is ticked")
    x, y = browser.evaluate(r"""(() => {
      const box = document.getElementById('every-column');
      box.scrollIntoView({block: 'center'});
      const r = box.getBoundingClientRect();
      return [r.left + r.width / 2, r.top + r.height / 2];
    })()""")
    browser.click(x, y)
    shown = browser.evaluate(
        "Array.from(document.querySelectorAll('th.extra')).filter(t => t.offsetParent !== null).length")
    require(shown == total, f"after ticking 'every column' {shown} of {total} extra columns show")
    print(f"check_page: every column: {total} hidden header cells shown by the switch: ok")


def check_figures(browser):
    """Every figure, loaded now rather than lazily, must decode (a broken link logs an error
    and leaves naturalWidth 0)."""
    result = browser.evaluate(r"""(async () => {
      const images = Array.from(document.images);
      images.forEach(img => { img.loading = 'eager'; });
      await Promise.all(images.map(img => img.decode().catch(() => null)));
      return [images.length, images.filter(img => img.naturalWidth === 0).map(img => img.src)];
    })()""")
    count, broken = result
    require(not broken, f"{len(broken)} of {count} figures did not load: {broken[:5]}")
    print(f"check_page: figures: {count} loaded: ok")


def check_screenshot(browser, save_to):
    from PIL import Image  # python3-pil, a dependency of Debian's python3-matplotlib

    browser.evaluate("window.scrollTo(0, 0)")
    png = browser.screenshot_png()
    if save_to:
        with open(save_to, "wb") as stream:
            stream.write(png)
    image = Image.open(io.BytesIO(png)).convert("RGB")
    width, height = image.size
    colours = image.getcolors(maxcolors=width * height)
    background = max(colours)[0]
    share = 1.0 - background / (width * height)
    require(width >= 800 and height >= 600, f"screenshot is {width}x{height} px")
    require(share > 0.02, f"screenshot is blank: {share:.1%} of pixels differ from the "
                          "background")
    require(len(colours) > 50, f"screenshot has only {len(colours)} colours")
    print(f"check_page: screenshot {width}x{height}: {share:.1%} of pixels not background, "
          f"{len(colours)} colours: ok" + (f" ({save_to})" if save_to else ""))


def check_page(page, screenshot):
    executable = find_chromium()
    with HeadlessChromium(executable) as browser:
        browser.load(page)
        tables = browser.evaluate("document.querySelectorAll('table.board').length")
        rows = browser.evaluate("document.querySelectorAll('table.board tbody tr').length")
        require(tables > 0 and rows > 0, f"the page shows {tables} tables, {rows} rows")
        print(f"check_page: loaded {page}: {tables} tables, {rows} rows")
        check_figures(browser)
        check_sorting(browser)
        check_parameters(browser)
        check_every_column(browser)
        check_screenshot(browser, screenshot)
        errors = browser.console_errors()
        require(not errors, "console errors:\n  " + "\n  ".join(errors))
        print("check_page: no console error")


def page_from_run(run_dir, scratch):
    """A scratch copy of the run folder's page-relevant files with a fresh page."""
    target = os.path.join(scratch, os.path.basename(os.path.normpath(run_dir)))
    shutil.copytree(run_dir, target, ignore=shutil.ignore_patterns(
        "runs", "estimates", "truth", "cache", "index.html"))
    subprocess.run(["/usr/bin/python3", PAGE_SCRIPT, target], check=True)
    return os.path.join(target, "index.html")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("page", nargs="?", help="the page to check")
    source.add_argument("--from-run", metavar="DIR", help="check a fresh page of this run folder")
    source.add_argument("--if-present", metavar="PAGE",
                        help="check this page if it exists, else skip (a committed page)")
    parser.add_argument("--screenshot", metavar="PNG", help="keep the screenshot here")
    args = parser.parse_args()
    if args.if_present:
        if not os.path.isfile(args.if_present):
            print(f"SKIPPED: {args.if_present} does not exist (yet): nothing to check")
            return SKIP
        args.page = args.if_present
    if find_chromium() is None:
        print("SKIPPED: no chromium found (install Debian's chromium, or set ESTBENCH_CHROMIUM)")
        return SKIP
    try:
        import websocket  # noqa: F401
    except ImportError:
        print("SKIPPED: python3-websocket is missing (Debian's python3-websocket drives Chromium)")
        return SKIP
    scratch = tempfile.mkdtemp(prefix="estbench_page_check_")
    try:
        page = page_from_run(args.from_run, scratch) if args.from_run else args.page
        require(os.path.isfile(page), f"{page}: no such page")
        check_page(page, args.screenshot)
    except (CheckFailed, BrowserError, subprocess.CalledProcessError) as error:
        print(f"check_page: FAILED: {error}")
        return 1
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    print("check_page: passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
