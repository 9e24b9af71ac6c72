# tests of matches: added as the library lands.
