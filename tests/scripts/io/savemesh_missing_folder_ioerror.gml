% saving into a folder that does not exist (inside the -o folder) is an ioerror
% args: -o /tmp/gmlrun_golden_io_missing -I {here}/../geometry
"../geometry/cube.inc" run
unitcube outdir "/nonexistent_gmlrun_dir/cube.stl" concat savemesh
% expect error: ioerror in 'savemesh'
