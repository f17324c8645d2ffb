% the sandbox: `run` of a script outside the readable places, through ../, is refused
"../geometry/cube.inc" run
% expect error: invalidfileaccess in 'run'
% expect stderr: tests/scripts/geometry/cube.inc
