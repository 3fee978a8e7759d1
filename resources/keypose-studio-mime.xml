<?xml version="1.0" encoding="UTF-8"?>
<!-- File types Keypose Studio opens that shared-mime-info does not know (installed into
     share/mime/packages; update-mime-database makes them known). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-keypose-session">
    <comment>Keypose Studio session</comment>
    <comment xml:lang="ja">キーポーズ・スタジオのセッション</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="text-x-generic"/>
    <!-- A session is JSON; its "schema" member names it. -->
    <magic priority="80">
      <match type="string" value="&quot;schema&quot;: &quot;keypose.session/" offset="0:4096"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-c3d">
    <comment>C3D motion capture</comment>
    <comment xml:lang="ja">C3D モーションキャプチャ</comment>
    <acronym>C3D</acronym>
    <expanded-acronym>Coordinate 3D</expanded-acronym>
    <generic-icon name="application-x-generic"/>
    <glob pattern="*.c3d"/>
    <!-- The header's second byte is 0x50 (https://www.c3d.org/HTML/Documents/c3dheader.htm). -->
    <magic priority="40">
      <match type="byte" value="0x50" offset="1"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-bvh">
    <comment>BVH motion capture</comment>
    <comment xml:lang="ja">BVH モーションキャプチャ</comment>
    <acronym>BVH</acronym>
    <expanded-acronym>Biovision Hierarchy</expanded-acronym>
    <sub-class-of type="text/plain"/>
    <glob pattern="*.bvh"/>
    <magic priority="50">
      <match type="string" value="HIERARCHY" offset="0:16"/>
    </magic>
  </mime-type>
  <mime-type type="text/x-acclaim-asf">
    <comment>Acclaim skeleton (ASF)</comment>
    <comment xml:lang="ja">Acclaim スケルトン (ASF)</comment>
    <sub-class-of type="text/plain"/>
    <!-- *.asf is also Microsoft's Advanced Systems Format (video/x-ms-asf): the content decides. -->
    <glob pattern="*.asf"/>
    <magic priority="60">
      <match type="string" value=":version" offset="0:512"/>
      <match type="string" value="# AST/ASF" offset="0"/>
    </magic>
  </mime-type>
  <mime-type type="text/x-acclaim-amc">
    <comment>Acclaim motion (AMC)</comment>
    <comment xml:lang="ja">Acclaim モーション (AMC)</comment>
    <sub-class-of type="text/plain"/>
    <glob pattern="*.amc"/>
    <magic priority="50">
      <match type="string" value=":FULLY-SPECIFIED" offset="0:512"/>
      <match type="string" value=":DEGREES" offset="0:512"/>
    </magic>
  </mime-type>
</mime-info>
