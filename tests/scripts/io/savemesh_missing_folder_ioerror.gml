% saving into a folder that does not exist is an ioerror
"../geometry/cube.inc" run
unitcube "/nonexistent_gmlrun_dir/cube.stl" savemesh
% expect error: ioerror in 'savemesh'
