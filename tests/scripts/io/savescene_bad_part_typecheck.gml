% each part must be [name mesh] or [name mesh color]
% args: -o /tmp/gmlrun_golden_io_badscene
[ [/base 5] ] outdir "/scene.glb" concat savescene
% expect error: typecheck in 'savescene'
