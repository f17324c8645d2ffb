% nested.inc: run from defs.inc; its relative path is taken from defs.inc's folder.
/fromnested 7 def
