/cell 10 default /radius 0.75 default /units "mm" default
artefact null eq { "no artefact" warn } if outdir length args length
<< /cell cell /radius radius >> 3.14159 3 fixed "a/b/c.stl" pathstem realtime pop
"bad radius" refuse
