<?xml version="1.0" encoding="UTF-8"?>
<!-- The Diaphane project file (.diaphane): versioned JSON that names the data, the materials,
     the light, the camera and the render settings. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-diaphane-project">
    <comment>Diaphane project</comment>
    <sub-class-of type="application/json"/>
    <icon name="org.diaphane.Diaphane"/>
    <glob pattern="*.diaphane"/>
  </mime-type>
</mime-info>
