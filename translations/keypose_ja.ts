<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja_JP" sourcelanguage="en">
<context>
    <name>kp::ui::MainWindow</name>
    <message>
        <source>Keypose Studio</source>
        <translation>キーポーズ・スタジオ</translation>
    </message>
    <message>
        <source>Open music and motion to find the key poses.</source>
        <translation>音楽とモーションを開いて、キーポーズ(とめ)を見つけましょう。</translation>
    </message>
</context>
</TS>
