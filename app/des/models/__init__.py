"""The dissertation's discrete-event models: chapter 2 manipulation (:mod:`.manipulation`) and chapter 4
scene generation (:mod:`.scene`)."""
