% defs.inc: run by io/run_* cases. It defines a name, leaves a value, and runs a file next to it.
/fromdefs 42 def
"left on the stack"
"nested.inc" run
