"""An OpenSim table (.sto, .mot) as the integration scripts read it."""


def read_table(path):
    """The table's columns after time, its times, and its rows (the values after time)."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    end = lines.index("endheader")
    columns = lines[end + 1].split("\t")[1:]
    rows = [[float(v) for v in line.split("\t")] for line in lines[end + 2:] if line.strip()]
    return columns, [r[0] for r in rows], [r[1:] for r in rows]
