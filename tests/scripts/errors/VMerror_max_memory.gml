% with --max-memory 8 (MB), keeping many strings alive runs out of memory
% args: --max-memory 8
[ 100000 { 1000 string } repeat ]
% expect error: VMerror
% expect stderr: --max-memory
