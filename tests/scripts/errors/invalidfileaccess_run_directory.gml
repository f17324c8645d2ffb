% run of a directory: invalidfileaccess, exit status 2
"." run
% expect error: invalidfileaccess in 'run'
