// The hold of ../rolling-hold/hold.geo at L/34, so that a minute of ship motion takes minutes.
h = 32.26 / 34;
Include "../rolling-hold/hold.geo";
