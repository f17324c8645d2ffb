% = of an array prints --nostringval--, as Ghostscript
[1 2 3] = {1} =
% expect: --nostringval--
% expect: --nostringval--
