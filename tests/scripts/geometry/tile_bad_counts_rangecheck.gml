% tile's counts are whole numbers of cells.
[ [(0,0,0) (1,0,0)] ] lines (0,0,0) (2.5,1,1) 10 tile
% expect error: rangecheck in 'tile'
% expect stderr: whole numbers
