# tests of referee: added as the library lands.
