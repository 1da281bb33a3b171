"""Reading flightsim MCAP logs into labelled arrays."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from mcap.reader import make_reader


@dataclass
class RunLog:
    """A read log: ``topics[topic][field]`` is a numpy array (None in JSON becomes NaN),
    ``log_time_ns[topic]`` the message times, ``metadata[name]`` the metadata records,
    ``attachments[name]`` raw attachment bytes, ``schemas[topic]`` the JSON schema."""

    path: Path
    topics: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)
    log_time_ns: dict[str, np.ndarray] = field(default_factory=dict)
    metadata: dict[str, dict[str, str]] = field(default_factory=dict)
    attachments: dict[str, bytes] = field(default_factory=dict)
    schemas: dict[str, dict] = field(default_factory=dict)

    def __getitem__(self, topic: str) -> dict[str, np.ndarray]:
        return self.topics[topic]

    def uav_ids(self) -> list[int]:
        ids = set()
        for t in self.topics:
            if t.startswith("/uav") and t.endswith("/state"):
                ids.add(int(t[4:].split("/")[0]))
        return sorted(ids)


def read_log(path: str | Path, topics: list[str] | None = None) -> RunLog:
    """Read every (or the named) topic of a flightsim MCAP log; CRCs are validated."""
    p = Path(path)
    out = RunLog(path=p)
    rows: dict[str, list[dict]] = {}
    times: dict[str, list[int]] = {}
    with p.open("rb") as f:
        reader = make_reader(f, validate_crcs=True)
        for schema, channel, message in reader.iter_messages(topics=topics):
            rec = json.loads(message.data)
            rows.setdefault(channel.topic, []).append(rec)
            times.setdefault(channel.topic, []).append(message.log_time)
            if channel.topic not in out.schemas and schema is not None:
                out.schemas[channel.topic] = json.loads(schema.data)
        for md in reader.iter_metadata():
            out.metadata[md.name] = dict(md.metadata)
        for att in reader.iter_attachments():
            out.attachments[att.name] = bytes(att.data)
    for topic, recs in rows.items():
        keys = list(recs[0])
        cols: dict[str, np.ndarray] = {}
        for k in keys:
            vals = [r.get(k) for r in recs]
            if all(isinstance(v, int | float) or v is None for v in vals):
                cols[k] = np.array([np.nan if v is None else v for v in vals], dtype=float)
            else:
                cols[k] = np.array(vals, dtype=object)
        out.topics[topic] = cols
        out.log_time_ns[topic] = np.array(times[topic], dtype=np.int64)
    return out
