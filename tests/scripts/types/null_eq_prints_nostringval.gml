% = of null prints --nostringval--, as in Ghostscript (cvs has no text for null)
null =
% expect: --nostringval--
