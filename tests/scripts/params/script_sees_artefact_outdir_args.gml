% a script sees artefact (null without one), outdir and args
artefact == outdir = args length =
% expect: null
% expect: .
% expect: 0
