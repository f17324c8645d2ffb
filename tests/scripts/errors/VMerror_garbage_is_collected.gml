% strings that are dropped at once are collected: the same allocation without keeping them fits
% args: --max-memory 8
100000 { 1000 string pop } repeat "fine" =
% expect: fine
