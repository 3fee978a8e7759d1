<?xml version="1.0"?>
<!DOCTYPE a [ <!ELEMENT a ANY> ]>
<a x='1' y="&lt;&#65;"><b/><?pi x?>text</a>
