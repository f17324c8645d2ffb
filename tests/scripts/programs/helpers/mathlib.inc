% mathlib.inc: small helpers run by programs/include_library.gml (not a case itself)
/square { dup mul } def
/hypot { dup mul exch dup mul add sqrt } def
/clamp01 { 0 max 1 min } def
