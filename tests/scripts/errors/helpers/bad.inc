% bad.inc: a file with an error on line 3, column 13, run by errors/error_in_included_file_position.gml
/ok 1 def
1 2 "three" add
