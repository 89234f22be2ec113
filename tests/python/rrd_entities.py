"""Reads an .rrd recording back with the rerun SDK: entity path -> the
archetypes logged there and how many rows. Used by tests/live_view.rs."""

import json
import sys

import rerun as rr


def entities(path):
    out = {}
    for chunk in rr.chunk.RrdReader(path).stream():
        e = out.setdefault(chunk.entity_path, {"rows": 0, "archetypes": set()})
        e["rows"] += chunk.num_rows
        for f in chunk.to_record_batch().schema:
            md = f.metadata or {}
            arch = md.get(b"rerun:archetype") or md.get(b"rerun.archetype")
            if arch:
                e["archetypes"].add(arch.decode().split(".")[-1])
    return {k: {"rows": v["rows"], "archetypes": sorted(v["archetypes"])} for k, v in out.items()}


if __name__ == "__main__":
    print(json.dumps(entities(sys.argv[1]), sort_keys=True))
