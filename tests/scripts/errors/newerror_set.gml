% $error /newerror is true after an error was caught
{1 0 div} stopped pop clear $error /newerror get =
% expect: true
