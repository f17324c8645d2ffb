% refuse stops the script with rangecheck and the message; uncaught, the exit status is 2
"checking" = "the units look wrong" refuse "never" =
% expect: checking
% expect error: rangecheck in 'refuse'
% expect stderr: the units look wrong
% exit: 2
