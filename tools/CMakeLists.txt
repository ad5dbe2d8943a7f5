# tools: filled in by later work
