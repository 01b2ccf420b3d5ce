"""Reading provenance.json for the report and the cost figure's host tag. The runner owns the
file's keys; this module only needs them to be JSON and shows whatever is there."""


def _find(value, names):
    """The first string value under one of `names` (case-insensitive), searched depth first."""
    if isinstance(value, dict):
        for key, item in value.items():
            if key.lower() in names and isinstance(item, (str, int, float)) and str(item):
                return str(item)
        for item in value.values():
            found = _find(item, names)
            if found:
                return found
    return None


def host_description(provenance):
    """The host's CPU as the provenance names it ('host_cpu', 'cpu', 'cpu_model', ...), or
    None. Cost figures carry it: they compare only on one machine."""
    if not provenance:
        return None
    return _find(provenance, {"host_cpu", "cpu", "cpu_model", "model_name", "processor"})


def flatten(provenance, prefix=""):
    """Scalar entries as (dotted key, text) and lists of flat records as (key, [dict, ...]),
    in the file's order; deeper lists are summarized by their length."""
    scalars, tables = [], []
    for key, value in provenance.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            inner_scalars, inner_tables = flatten(value, f"{name}.")
            scalars += inner_scalars
            tables += inner_tables
        elif isinstance(value, list) and value and all(isinstance(v, dict) for v in value):
            flat = all(not isinstance(v, (dict, list)) for record in value for v in record.values())
            if flat:
                tables.append((name, value))
            else:  # e.g. the provenance of merged shards, verbatim: too deep for a table
                scalars.append((name, f"{len(value)} records (see provenance.json)"))
        elif isinstance(value, list):
            scalars.append((name, ", ".join(str(v) for v in value)))
        else:
            scalars.append((name, "" if value is None else str(value)))
    return scalars, tables
