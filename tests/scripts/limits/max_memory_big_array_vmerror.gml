% with --max-memory an array that would pass it is refused before it is allocated
% args: --max-memory 64
100000000 array
% expect error: VMerror in 'array'
% expect stderr: --max-memory
