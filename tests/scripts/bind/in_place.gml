% bind changes the procedure itself and returns it
/p {add} def /p load bind pop /p load ==
% expect: {--add--}
