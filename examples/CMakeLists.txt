# examples: filled in by later work
