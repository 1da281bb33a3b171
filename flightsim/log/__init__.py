"""Run logs: the log contract, sinks (MCAP file, in-memory) and the reader."""

from flightsim.log.sink import LogSink, MemorySink, NullSink

__all__ = ["LogSink", "MemorySink", "NullSink"]
