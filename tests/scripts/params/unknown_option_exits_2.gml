% an unknown option is refused with exit status 2
% args: --no-such-option
"never" =
% exit: 2
% expect stderr: unknown option
