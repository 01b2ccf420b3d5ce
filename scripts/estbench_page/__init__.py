"""The static leaderboard page of a run folder, DIR/index.html (see docs/figures.md).

Modules: run_files (reading the folder's CSV, JSON and figure files, tolerant of added columns
and files), cells (grouping rows into scenario x rate x sensor cells and matching figures to
them), html_page (the HTML text), cli. page.css and page.js are inlined into the page.
"""
