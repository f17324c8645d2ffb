"esc \n \t \r \" \\ \0 \
 end" "bad \q" "open