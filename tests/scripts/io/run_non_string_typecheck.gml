% run takes a string path
42 run
% expect error: typecheck in 'run'
