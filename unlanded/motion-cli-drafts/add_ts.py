import re, sys
from xml.sax.saxutils import escape
path = sys.argv[1]
s = open(path, encoding='utf-8').read()
T = {
 "kp::ui::BodyMappingDialog": [
  ("Left hand","左手"),("Right hand","右手"),("Left foot","左足"),("Right foot","右足"),("Waist","腰"),
  ("Left shoulder","左肩"),("Right shoulder","右肩"),("Head","頭"),
  ("Labels without a prefix (%1 markers)","接頭辞のないラベル（マーカー %1 個）"),
  ("%1 (%2 markers)","%1（マーカー %2 個）"),
  ("Body mapping","身体マッピング"),("Subject","被験者"),
  ("The person to analyse; other subjects and objects are ignored","解析する人物。ほかの被験者や物体は無視されます"),
  ("Landmarks","ランドマーク"),("Markers of the landmark","ランドマークのマーカー"),
  ("Tick one marker, or several whose centre is the landmark","マーカーを一つ、または中心がランドマークになる複数のマーカーをチェックします"),
  ("What is still missing","まだ足りないもの"),("Suggest","提案"),
  ("Fill in what the marker names and the body's geometry suggest","マーカー名と身体の形から提案される割り当てで埋めます"),
  ("Load…","読み込み…"),("Save…","保存…"),
  ("Load a body mapping","身体マッピングを読み込む"),("Body mappings (*.json)","身体マッピング (*.json)"),
  ("Save the body mapping","身体マッピングを保存"),("Subject:","被験者:"),
  ("%1: not mapped","%1: 未割り当て"),("%1: %2","%1: %2"),
  ("Every landmark is mapped: the whole method can run.","すべてのランドマークが割り当てられています。手法全体を実行できます。"),
  ("Partial body: these speed curves cannot be measured: %1","身体の一部のみ: 次の速度曲線は計測できません: %1"),
  ("Not enough to analyse: %1","解析するには足りません: %1"),
  ("The mapping cannot be saved: %1","マッピングを保存できません: %1"),
  ("The mapping cannot be loaded: %1","マッピングを読み込めません: %1"),
 ],
 "kp::ui::MainWindow": [
  ("The markers are shown as they are, but the motion cannot be analysed: %1. Map the markers to the body.","マーカーはそのまま表示していますが、モーションを解析できません: %1。マーカーを身体に割り当ててください。"),
  ("Part of the body is missing, so some speed curves are not measured: %1. Key poses need two of the hands and feet and the centre of mass.","身体の一部がないため、一部の速度曲線は計測されません: %1。キーポーズには手と足のうち二つと重心が必要です。"),
  ("&Body mapping...","身体マッピング(&B)..."),
  ("Say which markers are the hands, feet, waist, shoulders and head","どのマーカーが手・足・腰・肩・頭かを指定します"),
  ("Open a motion file first: the mapping is made on its markers.","先にモーションファイルを開いてください。マッピングはそのマーカーに対して行います。"),
 ],
 "kp::ui::SkeletonView": [
  ("Labels","ラベル"),
  ("Write every marker's label beside it (L); otherwise only the label of the marker under the mouse","すべてのマーカーの横にラベルを表示します (L)。オフのときはマウスの下のマーカーのラベルだけを表示します"),
 ],
 "kp::ui::MarkerOverlay": [
  ("%1 of %2 markers in a gap: %3","%2 個中 %1 個のマーカーが欠落中: %3"),
 ],
 "kp::ui::MotionImportDialog": [
  ("Body mapping...","身体マッピング..."),
  ("Say which markers are the hands, feet, waist, shoulders and head","どのマーカーが手・足・腰・肩・頭かを指定します"),
 ],
}
def msg(src, tr):
    return "    <message>\n        <source>%s</source>\n        <translation>%s</translation>\n    </message>\n" % (escape(src, {"'":"&apos;"}), escape(tr))
for ctx, pairs in T.items():
    m = re.search(r"<context>\n    <name>%s</name>\n" % re.escape(ctx), s)
    block = "".join(msg(a,b) for a,b in pairs if "<source>%s</source>" % escape(a, {"'":"&apos;"}) not in s or True)
    if m:
        # insert before the closing </context> of this context, skipping sources already present in it
        end = s.index("</context>", m.end())
        body = s[m.end():end]
        add = "".join(msg(a,b) for a,b in pairs if "<source>%s</source>" % escape(a, {"'":"&apos;"}) not in body)
        s = s[:end] + add + s[end:]
    else:
        i = s.rindex("</TS>")
        s = s[:i] + "<context>\n    <name>%s</name>\n" % ctx + block + "</context>\n" + s[i:]
open(path, 'w', encoding='utf-8').write(s)
