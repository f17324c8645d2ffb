% composites and null have no text form: --nostringval-- (as Ghostscript)
[1] 20 string cvs = {1} 20 string cvs = 1 dict 20 string cvs = mark 20 string cvs = null 20 string cvs =
% expect: --nostringval--
% expect: --nostringval--
% expect: --nostringval--
% expect: --nostringval--
% expect: --nostringval--
