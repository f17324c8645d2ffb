% quit is not an error: stopped does not catch it
{quit} stopped "not reached" =
% exit: 0
