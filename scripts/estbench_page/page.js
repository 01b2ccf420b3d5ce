// Sorting the leaderboard tables by a click on a column header, and the "every column" switch.
// Plain DOM, no library: the page works opened from disk, offline.
(function () {
  "use strict";

  // The value a row sorts by in column `index`: data-v (the number as the CSV wrote it, or
  // the text), else nothing (an empty cell).
  function cellValue(row, index, numeric) {
    var cell = row.cells[index];
    var text = cell && cell.hasAttribute("data-v") ? cell.getAttribute("data-v") : "";
    if (text === "") return null;
    if (!numeric) return text.toLowerCase();
    var value = Number(text);
    return isFinite(value) ? value : null;
  }

  function compare(a, b, numeric) {
    if (numeric) return a - b;
    return a < b ? -1 : a > b ? 1 : 0;
  }

  // Ascending on the first click, then descending, alternately; empty cells stay last and ties
  // keep their current order (the rank order at first).
  function sortBy(header) {
    var row = header.parentNode;
    var table = header.closest("table");
    var index = Array.prototype.indexOf.call(row.cells, header);
    var numeric = header.getAttribute("data-type") === "num";
    var ascending = header.getAttribute("aria-sort") !== "ascending";
    Array.prototype.forEach.call(row.cells, function (other) {
      other.removeAttribute("aria-sort");
    });
    header.setAttribute("aria-sort", ascending ? "ascending" : "descending");
    var body = table.tBodies[0];
    var rows = Array.prototype.map.call(body.rows, function (r, position) {
      return { row: r, value: cellValue(r, index, numeric), position: position };
    });
    rows.sort(function (a, b) {
      if (a.value === null || b.value === null) {
        if (a.value === b.value) return a.position - b.position;
        return a.value === null ? 1 : -1;
      }
      var order = compare(a.value, b.value, numeric);
      if (!ascending) order = -order;
      return order !== 0 ? order : a.position - b.position;
    });
    rows.forEach(function (entry) { body.appendChild(entry.row); });
  }

  document.querySelectorAll("table.board thead th").forEach(function (header) {
    header.addEventListener("click", function () { sortBy(header); });
  });

  var every = document.getElementById("every-column");
  if (every) {
    every.addEventListener("change", function () {
      document.body.classList.toggle("every-column", every.checked);
    });
  }
})();
