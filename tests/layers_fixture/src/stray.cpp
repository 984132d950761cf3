// in no layer of the map
int stray = 0;
