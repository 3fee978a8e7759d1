<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja_JP" sourcelanguage="en">
<context>
    <name>kp::ParameterSpec</name>
    <message>
        <source>Slowest tempo</source>
        <translation>最も遅いテンポ</translation>
    </message>
    <message>
        <source>Slowest tempo the beat tracker considers, for music and for a rhythm read from the motion.</source>
        <translation>拍の追跡で考える最も遅いテンポ。音楽にも、動きから読み取るリズムにも使います。</translation>
    </message>
    <message>
        <source>Fastest tempo</source>
        <translation>最も速いテンポ</translation>
    </message>
    <message>
        <source>Fastest tempo the beat tracker considers.</source>
        <translation>拍の追跡で考える最も速いテンポ。</translation>
    </message>
    <message>
        <source>Low-pass cut-off</source>
        <translation>ローパスの遮断周波数</translation>
    </message>
    <message>
        <source>Zero-phase Butterworth cut-off applied to every point before speeds are taken.</source>
        <translation>速さを求める前に、すべての点にかけるゼロ位相バターワースフィルタの遮断周波数。</translation>
    </message>
    <message>
        <source>Longest gap filled</source>
        <translation>補間する最長の欠落</translation>
    </message>
    <message>
        <source>Marker gaps up to this long are interpolated; longer ones give no candidates.</source>
        <translation>この長さまでのマーカーの欠落は補間します。それより長い欠落からは候補を出しません。</translation>
    </message>
    <message>
        <source>Reference speed percentile</source>
        <translation>基準の速さのパーセンタイル</translation>
    </message>
    <message>
        <source>Each part&apos;s thresholds are fractions of this percentile of its own speed, so slow and fast dances need no tuning.</source>
        <translation>各部位の閾値は、その部位自身の速さのこのパーセンタイルに対する割合です。そのため遅い踊りでも速い踊りでも調整は要りません。</translation>
    </message>
    <message>
        <source>Beat window</source>
        <translation>拍の許容幅</translation>
    </message>
    <message>
        <source>A part supports a beat when its stop lies within ± this fraction of the (local) beat period of it.</source>
        <translation>部位の停止が、拍から(その場の)拍周期のこの割合 ± 以内にあれば、その部位はその拍を支持します。</translation>
    </message>
    <message>
        <source>Limbs needed</source>
        <translation>必要な手足の数</translation>
    </message>
    <message>
        <source>How many of {left hand, right hand, feet} must stop at a beat (with the CoM) for a key pose.</source>
        <translation>キーポーズとするために、{左手、右手、足} のうちいくつが(重心とともに)拍で止まる必要があるか。</translation>
    </message>
    <message>
        <source>Arrival window</source>
        <translation>到達の許容幅</translation>
    </message>
    <message>
        <source>Default variant: a limb must have come to rest within this many beat periods before the beat, so a pose held over several beats is one key pose, not one per beat.</source>
        <translation>既定の方式: 手足はその拍より前のこの拍周期数以内に静止していなければなりません。数拍にわたって保たれた姿勢は、拍ごとではなく一つのキーポーズになります。</translation>
    </message>
    <message>
        <source>Hands: still spans</source>
        <translation>手: 静止区間</translation>
    </message>
    <message>
        <source>Default variant: a hand supports a beat when it is still anywhere in the window (the flat bottom of a minimum-jerk stop), not only when its arg-min falls there.</source>
        <translation>既定の方式: 手の速さの最小点が幅の中になくても、幅の中のどこかで手が静止していれば(躍度最小の停止の平らな底)、その拍を支持します。</translation>
    </message>
    <message>
        <source>CoM and feet: stillness</source>
        <translation>重心と足: 静止</translation>
    </message>
    <message>
        <source>Default variant: the CoM and the feet support a beat when they are still in its window, however long they have been still (long stillness while only the arms dance).</source>
        <translation>既定の方式: 重心と足は、拍の幅の中で静止していれば、どれだけ長く静止していてもその拍を支持します(腕だけが踊る間の長い静止)。</translation>
    </message>
    <message>
        <source>Local beat period</source>
        <translation>その場の拍周期</translation>
    </message>
    <message>
        <source>Default variant: each beat&apos;s window follows the local beat period (tempo drift).</source>
        <translation>既定の方式: 各拍の幅はその場の拍周期に合わせます(テンポの揺れ)。</translation>
    </message>
    <message>
        <source>Require an arrival</source>
        <translation>到達を必須にする</translation>
    </message>
    <message>
        <source>Default variant: some limb must come to rest for the beat (within the arrival window), so a held pose is one key pose.</source>
        <translation>既定の方式: その拍のために(到達の許容幅の中で)どれかの手足が静止しなければなりません。保たれた姿勢は一つのキーポーズになります。</translation>
    </message>
    <message>
        <source>Half-tempo guard</source>
        <translation>半分のテンポの防止</translation>
    </message>
    <message>
        <source>Body slows on the beat</source>
        <translation>拍で全身が減速</translation>
    </message>
    <message>
        <source>For dances that rarely stop: a key pose also where the whole body slows down on a beat without coming to rest (a boundary between two movements).</source>
        <translation>ほとんど止まらない踊りのために: 全身が静止はしないが拍で減速するところ(二つの動きの境目)もキーポーズとします。</translation>
    </message>
    <message>
        <source>Slowing depth</source>
        <translation>減速の深さ</translation>
    </message>
    <message>
        <source>With the rule above: the body&apos;s lowest speed in the beat&apos;s window must be at most this percentage of its highest speed within a beat before and after.</source>
        <translation>上の規則で: 拍の許容幅の中での全身の最低速度は、前後一拍以内の最高速度のこの割合以下でなければなりません。</translation>
    </message>
    <message>
        <source>Default variant: when the dancer stops halfway between the beats about as often as on them, the beat tracker has halved the tempo and the grid is doubled.</source>
        <translation>既定の方式: 踊り手が拍の上と同じくらい拍と拍の中間でも止まるなら、拍の追跡がテンポを半分にしたとみなし、拍の格子を倍にします。</translation>
    </message>
    <message>
        <source>Hand stop speed</source>
        <translation>手の停止の速さ</translation>
    </message>
    <message>
        <source>A hand is stopped while slower than this fraction of its reference speed.</source>
        <translation>手の速さが基準の速さのこの割合より遅い間、手は止まっているとみなします。</translation>
    </message>
    <message>
        <source>Hand peak speed</source>
        <translation>手の山の速さ</translation>
    </message>
    <message>
        <source>Paper rules: two hand minima are separate stops only if the hand moves faster than this fraction between them.</source>
        <translation>論文の規則: 手の二つの極小は、その間に手がこの割合より速く動いたときだけ別々の停止とみなします。</translation>
    </message>
    <message>
        <source>Hand noise floor</source>
        <translation>手のノイズ下限</translation>
    </message>
    <message>
        <source>The hand stop speed is never below this, so marker noise alone is not motion.</source>
        <translation>手の停止の速さはこれを下回りません。マーカーのノイズだけでは動きとみなしません。</translation>
    </message>
    <message>
        <source>CoM stop speed</source>
        <translation>重心の停止の速さ</translation>
    </message>
    <message>
        <source>The centre of mass is stopped while slower than this fraction of its reference speed.</source>
        <translation>重心の速さが基準の速さのこの割合より遅い間、重心は止まっているとみなします。</translation>
    </message>
    <message>
        <source>CoM peak speed</source>
        <translation>重心の山の速さ</translation>
    </message>
    <message>
        <source>Paper rules: two CoM minima are separate stops only if the CoM moves faster than this fraction between them.</source>
        <translation>論文の規則: 重心の二つの極小は、その間に重心がこの割合より速く動いたときだけ別々の停止とみなします。</translation>
    </message>
    <message>
        <source>CoM noise floor</source>
        <translation>重心のノイズ下限</translation>
    </message>
    <message>
        <source>The CoM stop speed is never below this (a still body&apos;s CoM still jitters).</source>
        <translation>重心の停止の速さはこれを下回りません(静止した体でも重心はわずかに揺れます)。</translation>
    </message>
    <message>
        <source>Foot moving speed</source>
        <translation>足の移動の速さ</translation>
    </message>
    <message>
        <source>A foot is moving while faster than this fraction of its reference speed.</source>
        <translation>足の速さが基準の速さのこの割合より速い間、足は動いているとみなします。</translation>
    </message>
    <message>
        <source>Foot noise floor</source>
        <translation>足のノイズ下限</translation>
    </message>
    <message>
        <source>The foot moving speed is never below this, so a planted foot&apos;s jitter is not a step.</source>
        <translation>足の移動の速さはこれを下回りません。着いた足の揺れは一歩とみなしません。</translation>
    </message>
    <message>
        <source>Shortest step</source>
        <translation>最短の一歩</translation>
    </message>
    <message>
        <source>A foot movement counts only if the foot travels farther than this.</source>
        <translation>足がこれより遠くへ動いたときだけ、足の動きとして数えます。</translation>
    </message>
    <message>
        <source>Same movement within</source>
        <translation>同じ動作とみなす距離</translation>
    </message>
    <message>
        <source>Two primitives are the same movement when their hand, foot, waist and CoM-height paths differ by at most this (RMS over limbs, at the same fractions of their duration).</source>
        <translation>二つのプリミティブは、手・足・腰の軌跡と重心の高さの差（部位ごと、所要時間の同じ割合の時点での二乗平均平方根）がこの値以下のとき同じ動作とみなします。</translation>
    </message>
    <message>
        <source>Longest duration ratio</source>
        <translation>所要時間の最大比</translation>
    </message>
    <message>
        <source>Primitives whose lengths in beats differ by more than this factor are never the same movement.</source>
        <translation>拍数で数えた長さがこの倍率より大きく異なるプリミティブは、同じ動作とみなしません。</translation>
    </message>
    <message>
        <source>Mirrored repeats</source>
        <translation>左右反転の繰り返し</translation>
    </message>
    <message>
        <source>A movement danced with left and right swapped joins the class it mirrors (written A&apos;).</source>
        <translation>左右を入れ替えて踊られた動作を、元の動作のクラスに含めます（A′ と表記）。</translation>
    </message>
    <message>
        <source>Mirror evidence</source>
        <translation>左右反転の判定比</translation>
    </message>
    <message>
        <source>A repeat counts as mirrored when its mirror image is closer than this fraction of its distance as danced (symmetric movements stay unmirrored).</source>
        <translation>左右を入れ替えた像が、そのままの距離のこの割合より近いとき、その繰り返しを左右反転とみなします（左右対称の動作は反転としません）。</translation>
    </message>
</context>
<context>
    <name>kp::ui::ActionTooltips</name>
    <message>
        <source>%1 (%2)</source>
        <extracomment>An action&apos;s tooltip followed by its keyboard shortcuts, e.g. &quot;Accept (A)&quot;.</extracomment>
        <translation>%1 (%2)</translation>
    </message>
</context>
<context>
    <name>kp::ui::AnalysisRunner</name>
    <message>
        <source>unexpected error</source>
        <translation>予期しないエラー</translation>
    </message>
</context>
<context>
    <name>kp::ui::BodyMappingDialog</name>
    <message>
        <source>Left hand</source>
        <translation>左手</translation>
    </message>
    <message>
        <source>Right hand</source>
        <translation>右手</translation>
    </message>
    <message>
        <source>Left foot</source>
        <translation>左足</translation>
    </message>
    <message>
        <source>Right foot</source>
        <translation>右足</translation>
    </message>
    <message>
        <source>Waist</source>
        <translation>腰</translation>
    </message>
    <message>
        <source>Left shoulder</source>
        <translation>左肩</translation>
    </message>
    <message>
        <source>Right shoulder</source>
        <translation>右肩</translation>
    </message>
    <message>
        <source>Head</source>
        <translation>頭</translation>
    </message>
    <message>
        <source>Labels without a prefix (%1 markers)</source>
        <translation>接頭辞のないラベル（マーカー %1 個）</translation>
    </message>
    <message>
        <source>%1 (%2 markers)</source>
        <translation>%1（マーカー %2 個）</translation>
    </message>
    <message>
        <source>Body mapping</source>
        <translation>身体マッピング</translation>
    </message>
    <message>
        <source>Subject</source>
        <translation>被験者</translation>
    </message>
    <message>
        <source>The person to analyse; other subjects and objects are ignored</source>
        <translation>解析する人物。ほかの被験者や物体は無視されます</translation>
    </message>
    <message>
        <source>Landmarks</source>
        <translation>ランドマーク</translation>
    </message>
    <message>
        <source>Markers of the landmark</source>
        <translation>ランドマークのマーカー</translation>
    </message>
    <message>
        <source>Tick one marker, or several whose centre is the landmark</source>
        <translation>マーカーを一つ、または中心がランドマークになる複数のマーカーをチェックします</translation>
    </message>
    <message>
        <source>What is still missing</source>
        <translation>まだ足りないもの</translation>
    </message>
    <message>
        <source>Suggest</source>
        <translation>提案</translation>
    </message>
    <message>
        <source>Fill in what the marker names and the body&apos;s geometry suggest</source>
        <translation>マーカー名と身体の形から提案される割り当てで埋めます</translation>
    </message>
    <message>
        <source>Load…</source>
        <translation>読み込み…</translation>
    </message>
    <message>
        <source>Save…</source>
        <translation>保存…</translation>
    </message>
    <message>
        <source>Load a body mapping</source>
        <translation>身体マッピングを読み込む</translation>
    </message>
    <message>
        <source>Body mappings (*.json)</source>
        <translation>身体マッピング (*.json)</translation>
    </message>
    <message>
        <source>Save the body mapping</source>
        <translation>身体マッピングを保存</translation>
    </message>
    <message>
        <source>Subject:</source>
        <translation>被験者:</translation>
    </message>
    <message>
        <source>%1: not mapped</source>
        <translation>%1: 未割り当て</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Every landmark is mapped: the whole method can run.</source>
        <translation>すべてのランドマークが割り当てられています。手法全体を実行できます。</translation>
    </message>
    <message>
        <source>Partial body: these speed curves cannot be measured: %1</source>
        <translation>身体の一部のみ: 次の速度曲線は計測できません: %1</translation>
    </message>
    <message>
        <source>Not enough to analyse: %1</source>
        <translation>解析するには足りません: %1</translation>
    </message>
    <message>
        <source>The mapping cannot be saved: %1</source>
        <translation>マッピングを保存できません: %1</translation>
    </message>
    <message>
        <source>The mapping cannot be loaded: %1</source>
        <translation>マッピングを読み込めません: %1</translation>
    </message>
</context>
<context>
    <name>kp::ui::GuardedApplication</name>
    <message>
        <source>Out of memory: the last action could not be completed.</source>
        <translation>メモリが足りません。直前の操作は完了していません。</translation>
    </message>
    <message>
        <source>Unexpected error: %1</source>
        <translation>予期しないエラー: %1</translation>
    </message>
    <message>
        <source>Unexpected error.</source>
        <translation>予期しないエラー。</translation>
    </message>
</context>
<context>
    <name>kp::ui::KeyPoseGallery</name>
    <message>
        <source>Key pose gallery</source>
        <translation>キーポーズ一覧</translation>
    </message>
    <message>
        <source>Key pose thumbnails</source>
        <translation>キーポーズの縮小図</translation>
    </message>
    <message>
        <source>No key poses yet.</source>
        <translation>キーポーズはまだありません。</translation>
    </message>
    <message>
        <source>Detected</source>
        <translation>検出</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>基準</translation>
    </message>
</context>
<context>
    <name>kp::ui::KeyPoseLane</name>
    <message>
        <source>Detected</source>
        <translation>検出</translation>
    </message>
    <message>
        <source>Accepted</source>
        <translation>採用</translation>
    </message>
    <message>
        <source>Rejected</source>
        <translation>却下</translation>
    </message>
    <message>
        <source>Moved</source>
        <translation>移動</translation>
    </message>
    <message>
        <source>Added</source>
        <translation>追加</translation>
    </message>
    <message>
        <source>Key poses</source>
        <translation>キーポーズ</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>基準</translation>
    </message>
</context>
<context>
    <name>kp::ui::KeyPoseModel</name>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>Replace key poses with new detection</source>
        <translation>キーポーズを新しい検出で置き換え</translation>
    </message>
    <message>
        <source>Load reference annotation</source>
        <translation>基準の注釈を読み込み</translation>
    </message>
    <message>
        <source>Remove reference annotation</source>
        <translation>基準の注釈を外す</translation>
    </message>
    <message>
        <source>Accept key pose</source>
        <translation>キーポーズを採用</translation>
    </message>
    <message>
        <source>Reject key pose</source>
        <translation>キーポーズを却下</translation>
    </message>
    <message>
        <source>Move key pose</source>
        <translation>キーポーズを移動</translation>
    </message>
    <message>
        <source>Add key pose</source>
        <translation>キーポーズを追加</translation>
    </message>
    <message>
        <source>Delete key pose</source>
        <translation>キーポーズを削除</translation>
    </message>
    <message>
        <source>Edit key pose note</source>
        <translation>キーポーズのメモを編集</translation>
    </message>
    <message>
        <source>Move beat</source>
        <translation>拍を移動</translation>
    </message>
    <message>
        <source>Add beat</source>
        <translation>拍を追加</translation>
    </message>
    <message>
        <source>Delete beat</source>
        <translation>拍を削除</translation>
    </message>
    <message>
        <source>Add note</source>
        <translation>メモを追加</translation>
    </message>
    <message>
        <source>Edit note</source>
        <translation>メモを編集</translation>
    </message>
    <message>
        <source>Delete note</source>
        <translation>メモを削除</translation>
    </message>
</context>
<context>
    <name>kp::ui::KeyPoseNoteEditor</name>
    <message>
        <source>No key pose at the cursor</source>
        <translation>カーソルの位置にキーポーズはありません</translation>
    </message>
    <message>
        <source>Key pose at %1 s, %2</source>
        <translation>%1 秒のキーポーズ(%2)</translation>
    </message>
    <message>
        <source>&amp;Note:</source>
        <translation>メモ(&amp;N):</translation>
    </message>
    <message>
        <source>A note on this key pose</source>
        <translation>このキーポーズについてのメモ</translation>
    </message>
    <message>
        <source>Key pose note</source>
        <translation>キーポーズのメモ</translation>
    </message>
    <message>
        <source>A note on the key pose at the cursor; saved in the session and exported. Enter keeps it, Escape forgets the typing.</source>
        <translation>カーソルの位置のキーポーズについてのメモ。セッションに保存され、書き出しにも含まれます。Enter で確定、Escape で入力を取り消します。</translation>
    </message>
    <message>
        <source>Selected key pose</source>
        <translation>選択中のキーポーズ</translation>
    </message>
</context>
<context>
    <name>kp::ui::KeyPoseThumbnail</name>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>Key pose at %1, %2</source>
        <translation>%1 のキーポーズ、%2</translation>
    </message>
    <message>
        <source>Reference key pose at %1</source>
        <translation>%1 の基準キーポーズ</translation>
    </message>
    <message>
        <source>Click to move the cursor here</source>
        <translation>クリックするとカーソルがここへ移動します</translation>
    </message>
    <message>
        <source>detected, not reviewed</source>
        <translation>検出(未確認)</translation>
    </message>
    <message>
        <source>accepted</source>
        <translation>採用</translation>
    </message>
    <message>
        <source>moved</source>
        <translation>移動</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>却下</translation>
    </message>
    <message>
        <source>added</source>
        <translation>追加</translation>
    </message>
</context>
<context>
    <name>kp::ui::KeyReferenceDialog</name>
    <message>
        <source>%1 &gt; %2</source>
        <extracomment>The path of a submenu in the key reference, e.g. &quot;Edit &gt; Snap&quot;.</extracomment>
        <translation>%1 &gt; %2</translation>
    </message>
    <message>
        <source>Other keys</source>
        <translation>その他のキー</translation>
    </message>
    <message>
        <source>Mouse: timeline</source>
        <translation>マウス: タイムライン</translation>
    </message>
    <message>
        <source>Move the time cursor</source>
        <translation>時刻カーソルを動かす</translation>
    </message>
    <message>
        <source>Click or drag on a lane</source>
        <translation>レーンをクリック、またはドラッグ</translation>
    </message>
    <message>
        <source>Scroll through time</source>
        <translation>時間方向に送る</translation>
    </message>
    <message>
        <source>Move a key pose</source>
        <translation>キーポーズを移動</translation>
    </message>
    <message>
        <source>It snaps to beats, beat subdivisions and frames; a guide line shows the snap.</source>
        <translation>拍・拍の細分・フレームに吸着します。吸着先はガイド線で示されます。</translation>
    </message>
    <message>
        <source>Move a key pose freely</source>
        <translation>キーポーズを自由に移動</translation>
    </message>
    <message>
        <source>Shift+drag</source>
        <translation>Shift+ドラッグ</translation>
    </message>
    <message>
        <source>No snapping while Shift is held.</source>
        <translation>Shift を押している間は吸着しません。</translation>
    </message>
    <message>
        <source>Mouse: 3D view</source>
        <translation>マウス: 3D 表示</translation>
    </message>
    <message>
        <source>Drag</source>
        <translation>ドラッグ</translation>
    </message>
    <message>
        <source>Pan</source>
        <translation>平行移動</translation>
    </message>
    <message>
        <source>Zoom</source>
        <translation>拡大・縮小</translation>
    </message>
    <message>
        <source>Wheel</source>
        <translation>ホイール</translation>
    </message>
    <message>
        <source>Mouse: key pose gallery</source>
        <translation>マウス: キーポーズ一覧</translation>
    </message>
    <message>
        <source>Go to a key pose</source>
        <translation>キーポーズへ移動</translation>
    </message>
    <message>
        <source>Click its picture</source>
        <translation>その絵をクリック</translation>
    </message>
    <message>
        <source>Keys and Mouse</source>
        <translation>キーとマウス</translation>
    </message>
    <message>
        <source>&amp;Search:</source>
        <translation>検索(&amp;S):</translation>
    </message>
    <message>
        <source>An action or a key, e.g. Space</source>
        <translation>操作名またはキー(例: Space)</translation>
    </message>
    <message>
        <source>Search keys and actions</source>
        <translation>キーと操作を検索</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>操作</translation>
    </message>
    <message>
        <source>Keys or gesture</source>
        <translation>キー・マウス操作</translation>
    </message>
    <message>
        <source>What it does</source>
        <translation>内容</translation>
    </message>
    <message>
        <source>Keys and mouse gestures</source>
        <translation>キーとマウス操作の一覧</translation>
    </message>
    <message>
        <source>Zoom in and out</source>
        <translation>拡大・縮小</translation>
    </message>
    <message>
        <source>Round the pointer; every lane zooms together.</source>
        <translation>ポインタの位置を中心に、全レーンがそろって拡大・縮小します。</translation>
    </message>
    <message>
        <source>Shift+Wheel, or drag with the middle or right button</source>
        <translation>Shift+ホイール、または中ボタン・右ボタンでドラッグ</translation>
    </message>
    <message>
        <source>Select a time range</source>
        <translation>時間範囲を選ぶ</translation>
    </message>
    <message>
        <source>View &gt; Zoom to selection then shows just that range.</source>
        <translation>そのあと「表示 &gt; 選択範囲に合わせる」で、その範囲だけを表示します。</translation>
    </message>
    <message>
        <source>Drag it in the key pose lane</source>
        <translation>キーポーズのレーンでドラッグ</translation>
    </message>
    <message>
        <source>Hold Shift while dragging it</source>
        <translation>Shift を押しながらドラッグ</translation>
    </message>
    <message>
        <source>Turn round the dancer</source>
        <translation>踊り手のまわりを回る</translation>
    </message>
    <message>
        <source>The up axis stays upright.</source>
        <translation>上下の軸は傾きません。</translation>
    </message>
    <message>
        <source>Shift+drag, or drag with the middle button</source>
        <translation>Shift+ドラッグ、または中ボタンでドラッグ</translation>
    </message>
</context>
<context>
    <name>kp::ui::MainWindow</name>
    <message>
        <source>The analysis failed: %1</source>
        <translation>解析に失敗しました: %1</translation>
    </message>
    <message>
        <source>About Keypose Studio</source>
        <translation>キーポーズ・スタジオについて</translation>
    </message>
    <message>
        <source>Keypose Studio finds the key poses of a dance from its music and its motion capture (Shiratori, Nakazawa and Ikeuchi).</source>
        <translation>キーポーズ・スタジオは、踊りの音楽とモーションキャプチャから、その踊りのキーポーズ(とめ)を見つけます(白鳥・中澤・池内の手法)。</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>ファイル(&amp;F)</translation>
    </message>
    <message>
        <source>Open &amp;music...</source>
        <translation>音楽を開く(&amp;M)...</translation>
    </message>
    <message>
        <source>&amp;Open session...</source>
        <translation>セッションを開く(&amp;O)...</translation>
    </message>
    <message>
        <source>&amp;Save session</source>
        <translation>セッションを保存(&amp;S)</translation>
    </message>
    <message>
        <source>Save session &amp;as...</source>
        <translation>名前を付けてセッションを保存(&amp;A)...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>終了(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>表示(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Playback</source>
        <translation>再生(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Review</source>
        <translation>確認(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Analysis</source>
        <translation>解析(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;Run analysis again</source>
        <translation>もう一度解析(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Cancel analysis</source>
        <translation>解析を中止(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Motion only (baseline)</source>
        <translation>動きだけで解析(比較用の基本手法)(&amp;M)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>ヘルプ(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;Keyboard reference</source>
        <translation>キー操作一覧(&amp;K)</translation>
    </message>
    <message>
        <source>&amp;About Keypose Studio</source>
        <translation>キーポーズ・スタジオについて(&amp;A)</translation>
    </message>
    <message>
        <source>Transport</source>
        <translation>再生操作</translation>
    </message>
    <message>
        <source>%1: not a music, motion or session file this program reads.</source>
        <translation>%1: このプログラムが読める音楽・モーション・セッションのファイルではありません。</translation>
    </message>
    <message>
        <source>Open music</source>
        <translation>音楽を開く</translation>
    </message>
    <message>
        <source>Music (%1)</source>
        <translation>音楽 (%1)</translation>
    </message>
    <message>
        <source>Open motion</source>
        <translation>モーションを開く</translation>
    </message>
    <message>
        <source>Motion capture (%1)</source>
        <translation>モーションキャプチャ (%1)</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>セッションを開く</translation>
    </message>
    <message>
        <source>Sessions (*.json)</source>
        <translation>セッション (*.json)</translation>
    </message>
    <message>
        <source>The session cannot be opened: %1</source>
        <translation>セッションを開けません: %1</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 を保存しました</translation>
    </message>
    <message>
        <source>The session cannot be saved: %1</source>
        <translation>セッションを保存できません: %1</translation>
    </message>
    <message>
        <source>Save session</source>
        <translation>セッションを保存</translation>
    </message>
    <message>
        <source>Thresholds</source>
        <translation>閾値</translation>
    </message>
    <message>
        <source>&amp;Preferences...</source>
        <translation>環境設定(&amp;P)...</translation>
    </message>
    <message>
        <source>&amp;Import reference...</source>
        <translation>基準を読み込む(&amp;I)...</translation>
    </message>
    <message>
        <source>Load a reference annotation (JSON, CSV, Audacity labels or ELAN .eaf) to score the key poses against</source>
        <translation>キーポーズを採点するための基準の注釈(JSON、CSV、Audacity のラベル、ELAN .eaf)を読み込みます</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>書き出し(&amp;E)</translation>
    </message>
    <message>
        <source>Include &amp;rejected key poses</source>
        <translation>却下したキーポーズも含める(&amp;R)</translation>
    </message>
    <message>
        <source>List rejected key poses too, marked as rejected, in CSV, JSON, Audacity and ELAN</source>
        <translation>CSV、JSON、Audacity、ELAN に却下したキーポーズも「却下」の印を付けて書き出します</translation>
    </message>
    <message>
        <source>Key poses as &amp;CSV...</source>
        <translation>キーポーズを CSV で(&amp;C)...</translation>
    </message>
    <message>
        <source>Write the key poses and their review status as a CSV table</source>
        <translation>キーポーズと確認状態を CSV の表として書き出します</translation>
    </message>
    <message>
        <source>Key poses as &amp;JSON...</source>
        <translation>キーポーズを JSON で(&amp;J)...</translation>
    </message>
    <message>
        <source>Write the whole review and the parameters as JSON</source>
        <translation>確認の結果すべてとパラメータを JSON で書き出します</translation>
    </message>
    <message>
        <source>&amp;Audacity labels...</source>
        <translation>Audacity のラベル(&amp;A)...</translation>
    </message>
    <message>
        <source>Write the key poses as an Audacity label track</source>
        <translation>キーポーズを Audacity のラベルトラックとして書き出します</translation>
    </message>
    <message>
        <source>&amp;ELAN .eaf...</source>
        <translation>ELAN .eaf(&amp;E)...</translation>
    </message>
    <message>
        <source>Write the key poses and beats as ELAN tiers linked to the music</source>
        <translation>キーポーズと拍を、音楽に結び付いた ELAN の層として書き出します</translation>
    </message>
    <message>
        <source>C3D with key pose e&amp;vents...</source>
        <translation>キーポーズをイベントにした C3D(&amp;V)...</translation>
    </message>
    <message>
        <source>Write the motion capture as C3D with one event per key pose</source>
        <translation>モーションキャプチャを、キーポーズごとに一つのイベントを持つ C3D として書き出します</translation>
    </message>
    <message>
        <source>C&amp;lips per primitive...</source>
        <translation>動作プリミティブごとのクリップ(&amp;L)...</translation>
    </message>
    <message>
        <source>Write one motion file per motion primitive into a folder</source>
        <translation>動作プリミティブごとに一つのモーションファイルをフォルダへ書き出します</translation>
    </message>
    <message>
        <source>Key pose &amp;sheet (PDF)...</source>
        <translation>キーポーズ一覧表 (PDF)(&amp;S)...</translation>
    </message>
    <message>
        <source>Write a printable PDF sheet of the key poses with stick figures</source>
        <translation>棒人形つきのキーポーズ一覧表を、印刷できる PDF で書き出します</translation>
    </message>
    <message>
        <source>Timeline as &amp;PNG...</source>
        <translation>タイムラインを PNG で(&amp;P)...</translation>
    </message>
    <message>
        <source>Save a picture of the timeline at a chosen size, without the cursor</source>
        <translation>タイムラインを指定の大きさの画像として保存します (カーソルなし)</translation>
    </message>
    <message>
        <source>Timeline as S&amp;VG...</source>
        <translation>タイムラインを SVG で(&amp;V)...</translation>
    </message>
    <message>
        <source>Save the timeline as an SVG drawing at a chosen size, without the cursor</source>
        <translation>タイムラインを指定の大きさの SVG 図として保存します (カーソルなし)</translation>
    </message>
    <message>
        <source>Timeline as P&amp;DF...</source>
        <translation>タイムラインを PDF で(&amp;D)...</translation>
    </message>
    <message>
        <source>Save the timeline as a PDF page at a chosen size, without the cursor</source>
        <translation>タイムラインを指定の大きさの PDF ページとして保存します (カーソルなし)</translation>
    </message>
    <message>
        <source>a session never saved</source>
        <translation>一度も保存していないセッション</translation>
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation>保存していない作業の復元</translation>
    </message>
    <message>
        <source>Keypose Studio did not close cleanly. Edits of %1 autosaved at %2 can be recovered.</source>
        <translation>キーポーズ・スタジオは正常に終了しませんでした。%2 に自動保存された %1 の編集を復元できます。</translation>
    </message>
    <message>
        <source>&amp;Recover</source>
        <translation>復元(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Discard</source>
        <translation>破棄(&amp;D)</translation>
    </message>
    <message>
        <source>Recover the autosaved edits</source>
        <translation>自動保存された編集を復元します</translation>
    </message>
    <message>
        <source>Discard the autosaved edits</source>
        <translation>自動保存された編集を破棄します</translation>
    </message>
    <message>
        <source>The recovery file cannot be read: %1</source>
        <translation>復元用ファイルを読めません: %1</translation>
    </message>
    <message>
        <source>Import reference</source>
        <translation>基準の読み込み</translation>
    </message>
    <message>
        <source>References (*.json *.csv *.tsv *.txt *.eaf);;All files (*)</source>
        <translation>基準 (*.json *.csv *.tsv *.txt *.eaf);;すべてのファイル (*)</translation>
    </message>
    <message>
        <source>The reference cannot be imported: %1</source>
        <translation>基準を読み込めません: %1</translation>
    </message>
    <message>
        <source>Export clips into</source>
        <translation>クリップの書き出し先</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>書き出し</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 を書き出しました</translation>
    </message>
    <message>
        <source>en</source>
        <comment>language code of the key pose sheet: en or ja</comment>
        <translation>ja</translation>
    </message>
    <message>
        <source>The export failed: %1</source>
        <translation>書き出しに失敗しました: %1</translation>
    </message>
    <message>
        <source>Key poses</source>
        <translation>キーポーズ</translation>
    </message>
    <message>
        <source>3D view</source>
        <translation>3D 表示</translation>
    </message>
    <message>
        <source>No sound device: playing silently (%1)</source>
        <translation>サウンドデバイスがありません：無音で再生中（%1）</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>無題</translation>
    </message>
    <message>
        <source>%1[*] - Keypose Studio</source>
        <translation>%1[*] - Keypose Studio</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>未保存の変更</translation>
    </message>
    <message>
        <source>The review of %1 has changes that are not saved.</source>
        <translation>%1 のレビューには保存されていない変更があります。</translation>
    </message>
    <message>
        <source>an untitled session</source>
        <translation>無題のセッション</translation>
    </message>
    <message>
        <source>Save them before going on?</source>
        <translation>続ける前に保存しますか？</translation>
    </message>
    <message>
        <source>%1 has edits that were not saved, autosaved at %2. Recover them?</source>
        <translation>%1 には保存されていない編集があります（%2 に自動保存）。復元しますか？</translation>
    </message>
    <message>
        <source>The markers are shown as they are, but the motion cannot be analysed: %1. Map the markers to the body.</source>
        <translation>マーカーはそのまま表示していますが、モーションを解析できません: %1。マーカーを身体に割り当ててください。</translation>
    </message>
    <message>
        <source>Part of the body is missing, so some speed curves are not measured: %1. Key poses need two of the hands and feet and the centre of mass.</source>
        <translation>身体の一部がないため、一部の速度曲線は計測されません: %1。キーポーズには手と足のうち二つと重心が必要です。</translation>
    </message>
    <message>
        <source>&amp;Body mapping...</source>
        <translation>身体マッピング(&amp;B)...</translation>
    </message>
    <message>
        <source>Say which markers are the hands, feet, waist, shoulders and head</source>
        <translation>どのマーカーが手・足・腰・肩・頭かを指定します</translation>
    </message>
    <message>
        <source>Open a motion file first: the mapping is made on its markers.</source>
        <translation>先にモーションファイルを開いてください。マッピングはそのマーカーに対して行います。</translation>
    </message>
    <message>
        <source>Primitives</source>
        <translation>動作プリミティブ</translation>
    </message>
    <message>
        <source>&amp;Estimate offset...</source>
        <translation>オフセットを推定(&amp;E)...</translation>
    </message>
    <message>
        <source>Find the offset and drift that line the dancer&apos;s stops up with the music&apos;s beats</source>
        <translation>踊り手の静止が音楽の拍にそろうオフセットとドリフトを求めます</translation>
    </message>
    <message>
        <source>The offset is estimated from the music and the motion: open both first.</source>
        <translation>オフセットは音楽とモーションから推定します。先に両方を開いてください。</translation>
    </message>
    <message>
        <source>The offset cannot be estimated: too few stops, or no beats in the music.</source>
        <translation>オフセットを推定できません。静止が少なすぎるか、音楽に拍がありません。</translation>
    </message>
    <message>
        <source>&amp;Tap tempo</source>
        <translation>テンポをタップ(&amp;T)</translation>
    </message>
    <message>
        <source>Tap along with the beat while the music plays (T): after a pause of two seconds the beats are laid out at the tapped tempo</source>
        <translation>音楽の再生中に拍に合わせてタップします (T)。2 秒止めると、タップしたテンポで拍を並べ直します</translation>
    </message>
    <message>
        <source>Tap along while the music plays (Space plays).</source>
        <translation>音楽の再生中にタップしてください(Space で再生)。</translation>
    </message>
    <message>
        <source>Tap %1</source>
        <translation>タップ %1</translation>
    </message>
    <message>
        <source>Tap at least four beats, evenly, to give a tempo.</source>
        <translation>テンポを決めるには、少なくとも 4 拍を均等にタップしてください。</translation>
    </message>
    <message>
        <source>Tapped tempo: %1 BPM from %2 taps</source>
        <translation>タップしたテンポ: %1 BPM(%2 回のタップから)</translation>
    </message>
    <message>
        <source>Open mo&amp;tion...</source>
        <translation>モーションを開く(&amp;T)...</translation>
    </message>
    <message>
        <source>There are no beats yet to start a bar on.</source>
        <translation>小節を始める拍がまだありません。</translation>
    </message>
    <message>
        <source>%1 cannot be read, so the session keeps its files: %2</source>
        <translation>%1 は読めないため、セッションは元のファイルのままです: %2</translation>
    </message>
    <message>
        <source>%1 was read with repairs: %2.</source>
        <translation>%1 は補いながら読み込みました: %2。</translation>
    </message>
</context>
<context>
    <name>kp::ui::MarkerOverlay</name>
    <message>
        <source>%1 of %2 markers in a gap: %3</source>
        <translation>%2 個中 %1 個のマーカーが欠落中: %3</translation>
    </message>
</context>
<context>
    <name>kp::ui::MessageBanner</name>
    <message>
        <source>Close the message</source>
        <translation>メッセージを閉じる</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>メッセージ</translation>
    </message>
    <message>
        <source>What to do about the message</source>
        <translation>メッセージへの対処</translation>
    </message>
</context>
<context>
    <name>kp::ui::MotionImportDialog</name>
    <message>
        <source>Import motion</source>
        <translation>モーションの読み込み</translation>
    </message>
    <message>
        <source>Z is up</source>
        <translation>Z が上</translation>
    </message>
    <message>
        <source>Y is up</source>
        <translation>Y が上</translation>
    </message>
    <message>
        <source>Up axis</source>
        <translation>上の軸</translation>
    </message>
    <message>
        <source>Units</source>
        <translation>単位</translation>
    </message>
    <message>
        <source> frames/s</source>
        <translation> フレーム/秒</translation>
    </message>
    <message>
        <source>Frame rate</source>
        <translation>フレームレート</translation>
    </message>
    <message>
        <source>stated in the file</source>
        <translation>ファイルに記載</translation>
    </message>
    <message>
        <source>guessed</source>
        <translation>推定</translation>
    </message>
    <message>
        <source>Format %1. Up axis %2 (%3); units %4 (%5); %6 frames/s (%7).</source>
        <translation>形式 %1。上の軸 %2(%3)、単位 %4(%5)、%6 フレーム/秒(%7)。</translation>
    </message>
    <message>
        <source>Up axis:</source>
        <translation>上の軸:</translation>
    </message>
    <message>
        <source>Units:</source>
        <translation>単位:</translation>
    </message>
    <message>
        <source>Frame rate:</source>
        <translation>フレームレート:</translation>
    </message>
    <message>
        <source>Body mapping...</source>
        <translation>身体マッピング...</translation>
    </message>
    <message>
        <source>Say which markers are the hands, feet, waist, shoulders and head</source>
        <translation>どのマーカーが手・足・腰・肩・頭かを指定します</translation>
    </message>
    <message>
        <source>X is up</source>
        <translation>X が上</translation>
    </message>
</context>
<context>
    <name>kp::ui::MotionPreview</name>
    <message>
        <source>Preview of the first frame</source>
        <translation>最初のフレームのプレビュー</translation>
    </message>
    <message>
        <source>Nothing to preview</source>
        <translation>プレビューするものがありません</translation>
    </message>
    <message>
        <source>Height %1 m (grid: 1 m)</source>
        <translation>高さ %1 m(格子: 1 m)</translation>
    </message>
</context>
<context>
    <name>kp::ui::OffsetControl</name>
    <message>
        <source>Music offset:</source>
        <translation>音楽のずれ:</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ミリ秒</translation>
    </message>
    <message>
        <source>Music offset in milliseconds</source>
        <translation>音楽のずれ(ミリ秒)</translation>
    </message>
    <message>
        <source>Audio time = motion time + offset. Positive: the music starts earlier.</source>
        <translation>音楽の時刻 = モーションの時刻 + ずれ。正の値では音楽が早く始まります。</translation>
    </message>
    <message>
        <source>−10</source>
        <translation>−10</translation>
    </message>
    <message>
        <source>Offset 10 ms less</source>
        <translation>ずれを 10 ミリ秒減らす</translation>
    </message>
    <message>
        <source>+10</source>
        <translation>+10</translation>
    </message>
    <message>
        <source>Offset 10 ms more</source>
        <translation>ずれを 10 ミリ秒増やす</translation>
    </message>
</context>
<context>
    <name>kp::ui::OffsetEstimateDialog</name>
    <message>
        <source>offset %1 s</source>
        <translation>オフセット %1 秒</translation>
    </message>
    <message>
        <source>, drift %1 ppm</source>
        <translation>、ドリフト %1 ppm</translation>
    </message>
    <message>
        <source>Best: %1 (%2 of %3 stops on a beat).
Runner-up: %4 (%5 stops on a beat).
Confidence %6 (0: the two are as good, 1: a clear win). Now: %7.</source>
        <translation>最良: %1（%3 回の静止のうち %2 回が拍の上）。
次点: %4（拍の上の静止 %5 回）。
信頼度 %6（0: 両者が同等、1: 明らかな差）。現在: %7。</translation>
    </message>
    <message>
        <source>The two are close: play a few key poses with each before choosing.</source>
        <translation>二つの候補は接近しています。選ぶ前に、それぞれでいくつかのキーポーズを再生して確かめてください。</translation>
    </message>
    <message>
        <source>Estimated offset</source>
        <translation>推定したオフセット</translation>
    </message>
    <message>
        <source>Apply &amp;best</source>
        <translation>最良を適用(&amp;B)</translation>
    </message>
    <message>
        <source>Apply &amp;runner-up</source>
        <translation>次点を適用(&amp;R)</translation>
    </message>
    <message>
        <source>Apply the best offset</source>
        <translation>最良のオフセットを適用します</translation>
    </message>
    <message>
        <source>Apply the runner-up offset</source>
        <translation>次点のオフセットを適用します</translation>
    </message>
    <message>
        <source>The Onsets lane shows where the key poses would fall on the music: orange with the best, dashed purple with the runner-up.</source>
        <translation>「発音」レーンに、キーポーズが音楽のどこに来るかを示しています。橙は最良の推定、紫の破線は次点の場合です。</translation>
    </message>
</context>
<context>
    <name>kp::ui::OnsetLane</name>
    <message>
        <source>Onset function</source>
        <translation>発音時刻関数</translation>
    </message>
    <message>
        <source>Beats</source>
        <translation>拍</translation>
    </message>
    <message>
        <source>Edited beats</source>
        <translation>修正した拍</translation>
    </message>
    <message>
        <source>Onsets</source>
        <translation>発音</translation>
    </message>
    <message>
        <source>Bars</source>
        <translation>小節</translation>
    </message>
</context>
<context>
    <name>kp::ui::ParameterPanel</name>
    <message>
        <source>Beats</source>
        <translation>拍</translation>
    </message>
    <message>
        <source>Motion</source>
        <translation>動き</translation>
    </message>
    <message>
        <source>Hands (L red, R green)</source>
        <translation>手(左は赤、右は緑)</translation>
    </message>
    <message>
        <source>Feet</source>
        <translation>足</translation>
    </message>
    <message>
        <source>Centre of mass</source>
        <translation>重心</translation>
    </message>
    <message>
        <source>Key pose rule</source>
        <translation>キーポーズの規則</translation>
    </message>
    <message>
        <source>Thresholds</source>
        <translation>閾値</translation>
    </message>
    <message>
        <source>Preset</source>
        <translation>プリセット</translation>
    </message>
    <message>
        <source>Replace every threshold with a preset</source>
        <translation>すべての閾値をプリセットの値に置き換える</translation>
    </message>
    <message>
        <source>Preset:</source>
        <translation>プリセット:</translation>
    </message>
    <message>
        <source>Save...</source>
        <translation>保存...</translation>
    </message>
    <message>
        <source>Save preset</source>
        <translation>プリセットを保存</translation>
    </message>
    <message>
        <source>Save the thresholds in use as a preset of your own</source>
        <translation>使用中の閾値を自分のプリセットとして保存します</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>削除</translation>
    </message>
    <message>
        <source>Delete preset</source>
        <translation>プリセットを削除</translation>
    </message>
    <message>
        <source>Delete the selected preset of your own</source>
        <translation>選んだ自分のプリセットを削除します</translation>
    </message>
    <message>
        <source>%1 (yours)</source>
        <extracomment>A preset the user saved, by the name they gave it.</extracomment>
        <translation>%1(自分用)</translation>
    </message>
    <message>
        <source>Preset name:</source>
        <translation>プリセット名:</translation>
    </message>
    <message>
        <source>Default</source>
        <translation>既定</translation>
    </message>
    <message>
        <source>Paper&apos;s rules</source>
        <translation>論文の規則</translation>
    </message>
    <message>
        <source>Slow dance</source>
        <translation>ゆっくりした踊り</translation>
    </message>
    <message>
        <source>Fast dance</source>
        <translation>速い踊り</translation>
    </message>
    <message>
        <source>Rarely stopping dance</source>
        <translation>ほとんど止まらない踊り</translation>
    </message>
    <message>
        <source>BPM</source>
        <comment>unit: beats per minute</comment>
        <translation>BPM</translation>
    </message>
    <message>
        <source>Hz</source>
        <comment>unit: hertz</comment>
        <translation>Hz</translation>
    </message>
    <message>
        <source>s</source>
        <comment>unit: seconds</comment>
        <translation>秒</translation>
    </message>
    <message>
        <source>m</source>
        <comment>unit: metres</comment>
        <translation>m</translation>
    </message>
    <message>
        <source>m/s</source>
        <comment>unit: metres per second</comment>
        <translation>m/s</translation>
    </message>
    <message>
        <source>%</source>
        <comment>unit: percent</comment>
        <translation>%</translation>
    </message>
    <message>
        <source>limbs</source>
        <comment>unit of a count of limbs</comment>
        <translation>本</translation>
    </message>
    <message>
        <source>× beat period</source>
        <comment>unit: times the beat period</comment>
        <translation>× 拍周期</translation>
    </message>
    <message>
        <source>× reference</source>
        <comment>unit: times the part&apos;s reference speed</comment>
        <translation>× 基準</translation>
    </message>
    <message>
        <source>%1 (modified)</source>
        <extracomment>The preset chooser once a threshold was changed away from the preset chosen.</extracomment>
        <translation>%1(変更あり)</translation>
    </message>
    <message>
        <source>Custom</source>
        <extracomment>Thresholds that are no preset (e.g. a session&apos;s own).</extracomment>
        <translation>独自の設定</translation>
    </message>
    <message>
        <source>Structure (movement classes)</source>
        <translation>構成（動作クラス）</translation>
    </message>
    <message>
        <source>×</source>
        <comment>unit: a ratio of two quantities</comment>
        <translation>倍</translation>
    </message>
</context>
<context>
    <name>kp::ui::PlaybackClock</name>
    <message>
        <source>No sound device: playing silently.</source>
        <translation>音声装置がありません。音を出さずに再生します。</translation>
    </message>
    <message>
        <source>The music cannot be played (%1): playing silently.</source>
        <translation>音楽を再生できません(%1)。音を出さずに再生します。</translation>
    </message>
    <message>
        <source>The sound device does not advance: playing silently.</source>
        <translation>音声装置が進みません。音を出さずに再生します。</translation>
    </message>
</context>
<context>
    <name>kp::ui::PreferencesDialog</name>
    <message>
        <source>Preferences</source>
        <translation>環境設定</translation>
    </message>
    <message>
        <source>Interface &amp;language:</source>
        <translation>表示言語(&amp;L):</translation>
    </message>
    <message>
        <source>The language of menus, labels and messages. It changes at once.</source>
        <translation>メニュー・表示・メッセージの言語です。すぐに切り替わります。</translation>
    </message>
    <message>
        <source>Text &amp;size:</source>
        <translation>文字の大きさ(&amp;S):</translation>
    </message>
    <message>
        <source> %</source>
        <extracomment>Suffix of the text size, in percent of the system&apos;s normal size.</extracomment>
        <translation> %</translation>
    </message>
    <message>
        <source>Size of all interface text, in percent of the system&apos;s normal size.</source>
        <translation>画面の文字すべての大きさ(システム標準に対する百分率)。</translation>
    </message>
</context>
<context>
    <name>kp::ui::PrimitivesPanel</name>
    <message>
        <source>Primitives</source>
        <translation>動作プリミティブ</translation>
    </message>
    <message>
        <source>Movement classes</source>
        <translation>動作クラス</translation>
    </message>
    <message>
        <source>Class</source>
        <translation>クラス</translation>
    </message>
    <message>
        <source>Count</source>
        <translation>回数</translation>
    </message>
    <message>
        <source>Spread</source>
        <translation>ばらつき</translation>
    </message>
    <message>
        <source>No primitives yet: the structure appears once key poses are found.</source>
        <translation>まだプリミティブはありません。キーポーズが見つかると構成が表示されます。</translation>
    </message>
    <message>
        <source>Structure: %1</source>
        <translation>構成: %1</translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
    <message>
        <source>Class %1: click to go to its typical example</source>
        <translation>クラス %1: クリックで代表例へ移動します</translation>
    </message>
    <message>
        <source>%1 – %2</source>
        <translation>%1 – %2</translation>
    </message>
    <message>
        <source>(mirrored)</source>
        <translation>（左右反転）</translation>
    </message>
    <message>
        <source>(typical)</source>
        <translation>（代表例）</translation>
    </message>
    <message>
        <source>&amp;Name…</source>
        <translation>名前(&amp;N)…</translation>
    </message>
    <message>
        <source>Give the class a name (e.g. 手拍子); it stays with the movement when the analysis runs again</source>
        <translation>動作クラスに名前を付けます（例: 手拍子）。解析をやり直しても名前はその動作に残ります</translation>
    </message>
    <message>
        <source>&amp;Merge into</source>
        <translation>統合先(&amp;M)</translation>
    </message>
    <message>
        <source>Make this class and another one the same movement</source>
        <translation>このクラスと別のクラスを同じ動作にまとめます</translation>
    </message>
    <message>
        <source>M&amp;ove to</source>
        <translation>移動先(&amp;O)</translation>
    </message>
    <message>
        <source>Put this occurrence in another class</source>
        <translation>この出現を別のクラスに移します</translation>
    </message>
    <message>
        <source>&amp;Split off</source>
        <translation>分割(&amp;S)</translation>
    </message>
    <message>
        <source>Make the selected occurrences a class of their own</source>
        <translation>選んだ出現を新しいクラスに分けます</translation>
    </message>
    <message>
        <source>A new class</source>
        <translation>新しいクラス</translation>
    </message>
    <message>
        <source>Name class %1</source>
        <translation>クラス %1 の名前</translation>
    </message>
    <message>
        <source>Name of movement class %1 (empty: none):</source>
        <translation>動作クラス %1 の名前 (空欄: なし):</translation>
    </message>
</context>
<context>
    <name>kp::ui::RecentFiles</name>
    <message>
        <source>Open &amp;Recent</source>
        <translation>最近使ったファイル(&amp;R)</translation>
    </message>
</context>
<context>
    <name>kp::ui::ReviewSession</name>
    <message>
        <source>Open music</source>
        <translation>音楽を開く</translation>
    </message>
    <message>
        <source>Open motion</source>
        <translation>モーションを開く</translation>
    </message>
    <message>
        <source>Change offset</source>
        <translation>オフセットの変更</translation>
    </message>
    <message>
        <source>Change method</source>
        <translation>手法の変更</translation>
    </message>
    <message>
        <source>Set tempo</source>
        <translation>テンポの設定</translation>
    </message>
    <message>
        <source>Change thresholds</source>
        <translation>しきい値の変更</translation>
    </message>
    <message>
        <source>Change motion import</source>
        <translation>モーション読み込み設定の変更</translation>
    </message>
    <message>
        <source>Apply estimated offset</source>
        <translation>推定したオフセットを適用</translation>
    </message>
    <message>
        <source>Mark the bars</source>
        <translation>小節の指定</translation>
    </message>
    <message>
        <source>Use the detected bars</source>
        <translation>検出した小節に戻す</translation>
    </message>
</context>
<context>
    <name>kp::ui::SessionAutosave</name>
    <message>
        <source>Cannot create the recovery folder %1</source>
        <translation>復元用フォルダ %1 を作成できません</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>自動保存に失敗しました: %1</translation>
    </message>
</context>
<context>
    <name>kp::ui::SkeletonGlWidget</name>
    <message>
        <source>OpenGL %1.%2 only; the 3D view needs OpenGL 3.3.</source>
        <translation>OpenGL %1.%2 しかありません。3D 表示には OpenGL 3.3 が必要です。</translation>
    </message>
</context>
<context>
    <name>kp::ui::SkeletonView</name>
    <message>
        <source>3D skeleton view</source>
        <translation>3D 骨格表示</translation>
    </message>
    <message>
        <source>3D view camera</source>
        <translation>3D 表示のカメラ</translation>
    </message>
    <message>
        <source>Front</source>
        <translation>正面</translation>
    </message>
    <message>
        <source>Look at the dancer from the front</source>
        <translation>踊り手を正面から見る</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>側面</translation>
    </message>
    <message>
        <source>Look at the dancer from their left side</source>
        <translation>踊り手を左側から見る</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>真上</translation>
    </message>
    <message>
        <source>Look down on the dancer from above</source>
        <translation>踊り手を真上から見下ろす</translation>
    </message>
    <message>
        <source>Frame all</source>
        <translation>全体を表示</translation>
    </message>
    <message>
        <source>Fit the whole dance into the view</source>
        <translation>踊り全体が収まるように表示</translation>
    </message>
    <message>
        <source>3D view unavailable</source>
        <translation>3D 表示は使えません</translation>
    </message>
    <message>
        <source>OpenGL is not available on this display.</source>
        <translation>このディスプレイでは OpenGL が使えません。</translation>
    </message>
    <message>
        <source>3D skeleton</source>
        <translation>3D 骨格</translation>
    </message>
    <message>
        <source>Drag to turn round the dancer, middle-drag or Shift+drag to pan, wheel to zoom.</source>
        <translation>ドラッグで踊り手のまわりを回り、中ボタンか Shift+ドラッグで平行移動、ホイールで拡大・縮小します。</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Only OpenGL ES is available; the 3D view needs OpenGL 3.3.</source>
        <translation>OpenGL ES しかありません。3D 表示には OpenGL 3.3 が必要です。</translation>
    </message>
    <message>
        <source>OpenGL %1.%2 only; the 3D view needs OpenGL 3.3.</source>
        <translation>OpenGL %1.%2 しかありません。3D 表示には OpenGL 3.3 が必要です。</translation>
    </message>
    <message>
        <source>The 3D view is off: %1</source>
        <translation>3D 表示は停止中です: %1</translation>
    </message>
    <message>
        <source>Labels</source>
        <translation>ラベル</translation>
    </message>
    <message>
        <source>Write every marker&apos;s label beside it (L); otherwise only the label of the marker under the mouse</source>
        <translation>すべてのマーカーの横にラベルを表示します (L)。オフのときはマウスの下のマーカーのラベルだけを表示します</translation>
    </message>
</context>
<context>
    <name>kp::ui::SpectrogramLane</name>
    <message>
        <source>Spectrogram</source>
        <translation>スペクトル</translation>
    </message>
    <message>
        <source>Beats</source>
        <translation>拍</translation>
    </message>
    <message>
        <source>%1 kHz</source>
        <translation>%1 kHz</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>Edited beats</source>
        <translation>修正した拍</translation>
    </message>
    <message>
        <source>Bars</source>
        <translation>小節</translation>
    </message>
</context>
<context>
    <name>kp::ui::SpeedLane</name>
    <message>
        <source>L hand</source>
        <translation>左手</translation>
    </message>
    <message>
        <source>R hand</source>
        <translation>右手</translation>
    </message>
    <message>
        <source>L foot</source>
        <translation>左足</translation>
    </message>
    <message>
        <source>R foot</source>
        <translation>右足</translation>
    </message>
    <message>
        <source>CoM</source>
        <translation>重心</translation>
    </message>
    <message>
        <source>Candidates</source>
        <translation>候補</translation>
    </message>
</context>
<context>
    <name>kp::ui::StatusSummary</name>
    <message>
        <source>Analysis progress</source>
        <translation>解析の進み具合</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>中止</translation>
    </message>
    <message>
        <source>Cancel the analysis</source>
        <translation>解析を中止</translation>
    </message>
    <message>
        <source>Stop the analysis that is running</source>
        <translation>実行中の解析を止める</translation>
    </message>
    <message>
        <source>Tempo</source>
        <translation>テンポ</translation>
    </message>
    <message>
        <source>Beat count</source>
        <translation>拍数</translation>
    </message>
    <message>
        <source>Key poses reviewed</source>
        <translation>確認済みのキーポーズ</translation>
    </message>
    <message>
        <source>Tempo: —</source>
        <translation>テンポ: —</translation>
    </message>
    <message>
        <source>Tempo: %1 BPM (beat %2 s)</source>
        <translation>テンポ: %1 BPM(1 拍 %2 秒)</translation>
    </message>
    <message numerus="yes">
        <source>%n beat(s)</source>
        <translation>
            <numerusform>%n 拍</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n key pose(s), %1 reviewed</source>
        <translation>
            <numerusform>キーポーズ %n 個(確認済み %1)</numerusform>
        </translation>
    </message>
    <message>
        <source>Score against the reference</source>
        <translation>基準との比較</translation>
    </message>
    <message>
        <source>Detection rate, false detections and F1 of the key poses against the imported reference</source>
        <translation>読み込んだ基準に対するキーポーズの検出率、過検出、F1</translation>
    </message>
    <message>
        <source>Reference: detection %1%, %2 false, F1 %3</source>
        <translation>基準: 検出率 %1%、過検出 %2、F1 %3</translation>
    </message>
    <message>
        <source>Fix</source>
        <translation>修正</translation>
    </message>
    <message>
        <source>Fix the tempo</source>
        <translation>テンポを修正</translation>
    </message>
    <message>
        <source>Twice as fast (×2)</source>
        <translation>2 倍の速さ(×2)</translation>
    </message>
    <message>
        <source>Half as fast (×½)</source>
        <translation>半分の速さ(×½)</translation>
    </message>
    <message>
        <source>Three beats for two (×3/2)</source>
        <translation>2 拍を 3 拍に(×3/2)</translation>
    </message>
    <message>
        <source>Two beats for three (×2/3)</source>
        <translation>3 拍を 2 拍に(×2/3)</translation>
    </message>
    <message>
        <source>The detected tempo</source>
        <translation>検出したテンポ</translation>
    </message>
    <message>
        <source>from the music</source>
        <translation>音楽から</translation>
    </message>
    <message>
        <source>from the motion</source>
        <translation>動きから</translation>
    </message>
    <message>
        <source>tapped</source>
        <translation>タップ</translation>
    </message>
    <message>
        <source>typed in</source>
        <translation>入力値</translation>
    </message>
    <message>
        <source>Tempo: %1 BPM (beat %2 s, %3)</source>
        <translation>テンポ: %1 BPM(1 拍 %2 秒、%3)</translation>
    </message>
    <message>
        <source>%1 BPM (the motion&apos;s support %2)</source>
        <translation>%1 BPM(動きによる支持 %2)</translation>
    </message>
    <message>
        <source>%1 BPM (the body&apos;s bounce, periodicity %2)</source>
        <translation>%1 BPM(体の上下動、周期性 %2)</translation>
    </message>
    <message>
        <source>%1 BPM (the steps, periodicity %2)</source>
        <translation>%1 BPM(足の運び、周期性 %2)</translation>
    </message>
    <message>
        <source>Correct the tempo: twice or half as fast, 3:2 or 2:3 (the beats are laid out again from the first one), or back to the detected tempo; or say where the bars start. T taps the tempo while playing.</source>
        <translation>テンポを修正します: 2 倍、半分、3:2、2:3(拍は最初の拍から並べ直します)、または検出したテンポに戻します。小節の始まりも指定できます。再生中は T でテンポをタップできます。</translation>
    </message>
    <message>
        <source>A bar starts on the beat at the cursor</source>
        <translation>カーソルの拍から小節を始める</translation>
    </message>
    <message>
        <source>The detected bars</source>
        <translation>検出した小節</translation>
    </message>
</context>
<context>
    <name>kp::ui::StructureLane</name>
    <message>
        <source>Form</source>
        <translation>構成</translation>
    </message>
</context>
<context>
    <name>kp::ui::StructureResolver</name>
    <message>
        <source>Merge movement classes</source>
        <translation>動作クラスの統合</translation>
    </message>
    <message>
        <source>Split movement class</source>
        <translation>動作クラスの分割</translation>
    </message>
    <message>
        <source>Move primitive to class</source>
        <translation>プリミティブを別のクラスへ移動</translation>
    </message>
    <message>
        <source>Name movement class</source>
        <translation>動作クラスに名前を付ける</translation>
    </message>
</context>
<context>
    <name>kp::ui::ThresholdDrag</name>
    <message>
        <source>%1: %2 m/s (%3 %4, held at its lower limit)</source>
        <translation>%1: %2 m/s(%3 %4、下限で固定)</translation>
    </message>
    <message>
        <source>%1: %2 m/s (%3 %4)</source>
        <translation>%1: %2 m/s(%3 %4)</translation>
    </message>
</context>
<context>
    <name>kp::ui::TimeReadout</name>
    <message>
        <source>Current time</source>
        <translation>現在の時刻</translation>
    </message>
    <message>
        <source>The cursor&apos;s time (minutes:seconds.milliseconds). Type a time and press Return to go there.</source>
        <translation>カーソルの時刻（分:秒.ミリ秒）。時刻を入力して Return キーを押すとその位置へ移動します。</translation>
    </message>
</context>
<context>
    <name>kp::ui::TimelinePictureDialog</name>
    <message>
        <source>Timeline picture</source>
        <translation>タイムラインの画像</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source> dpi</source>
        <translation> dpi</translation>
    </message>
    <message>
        <source>&amp;Width:</source>
        <translation>幅(&amp;W):</translation>
    </message>
    <message>
        <source>&amp;Height:</source>
        <translation>高さ(&amp;H):</translation>
    </message>
    <message>
        <source>&amp;Resolution:</source>
        <translation>解像度(&amp;R):</translation>
    </message>
</context>
<context>
    <name>kp::ui::TimelineWidget</name>
    <message>
        <source>Timeline</source>
        <translation>タイムライン</translation>
    </message>
    <message>
        <source>Timeline lanes</source>
        <translation>タイムラインのレーン</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>時刻 (秒)</translation>
    </message>
</context>
<context>
    <name>kp::ui::TuningResultsView</name>
    <message>
        <source>Results</source>
        <translation>結果</translation>
    </message>
    <message>
        <source>Tuning results</source>
        <translation>調整の結果</translation>
    </message>
    <message>
        <source>Music-aware</source>
        <translation>音楽を考慮</translation>
    </message>
    <message>
        <source>Motion only</source>
        <translation>動きのみ</translation>
    </message>
    <message>
        <source>Key poses</source>
        <translation>キーポーズ</translation>
    </message>
    <message>
        <source>Detection rate</source>
        <translation>検出率</translation>
    </message>
    <message>
        <source>False detections</source>
        <translation>過検出</translation>
    </message>
    <message>
        <source>F1</source>
        <translation>F1</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1、%2</translation>
    </message>
    <message>
        <source>Scoring tolerance</source>
        <translation>照合の許容幅</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>Load a reference to score the thresholds.</source>
        <translation>基準を読み込むと、閾値ごとの成績を表示します。</translation>
    </message>
    <message numerus="yes">
        <source>%n reference key pose(s), matched within %1 s.</source>
        <translation>
            <numerusform>基準キーポーズ %n 個(許容幅 %1 秒で照合)。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kp::ui::WorkspaceActions</name>
    <message>
        <source>Play / pause</source>
        <translation>再生 / 一時停止</translation>
    </message>
    <message>
        <source>Play or pause the music and the dance</source>
        <translation>音楽と踊りを再生、または一時停止</translation>
    </message>
    <message>
        <source>Back one frame</source>
        <translation>1 フレーム戻る</translation>
    </message>
    <message>
        <source>Move the cursor one motion frame back</source>
        <translation>カーソルをモーションの 1 フレーム前へ</translation>
    </message>
    <message>
        <source>Forward one frame</source>
        <translation>1 フレーム進む</translation>
    </message>
    <message>
        <source>Move the cursor one motion frame on</source>
        <translation>カーソルをモーションの 1 フレーム先へ</translation>
    </message>
    <message>
        <source>Back ten frames</source>
        <translation>10 フレーム戻る</translation>
    </message>
    <message>
        <source>Move the cursor ten frames back</source>
        <translation>カーソルを 10 フレーム前へ</translation>
    </message>
    <message>
        <source>Forward ten frames</source>
        <translation>10 フレーム進む</translation>
    </message>
    <message>
        <source>Move the cursor ten frames on</source>
        <translation>カーソルを 10 フレーム先へ</translation>
    </message>
    <message>
        <source>Previous key pose</source>
        <translation>前のキーポーズ</translation>
    </message>
    <message>
        <source>Go to the previous key pose</source>
        <translation>前のキーポーズへ移動</translation>
    </message>
    <message>
        <source>Next key pose</source>
        <translation>次のキーポーズ</translation>
    </message>
    <message>
        <source>Go to the next key pose</source>
        <translation>次のキーポーズへ移動</translation>
    </message>
    <message>
        <source>Previous beat</source>
        <translation>前の拍</translation>
    </message>
    <message>
        <source>Go to the previous beat</source>
        <translation>前の拍へ移動</translation>
    </message>
    <message>
        <source>Next beat</source>
        <translation>次の拍</translation>
    </message>
    <message>
        <source>Go to the next beat</source>
        <translation>次の拍へ移動</translation>
    </message>
    <message>
        <source>Normal speed</source>
        <translation>通常の速さ</translation>
    </message>
    <message>
        <source>Half speed</source>
        <translation>1/2 の速さ</translation>
    </message>
    <message>
        <source>Quarter speed</source>
        <translation>1/4 の速さ</translation>
    </message>
    <message>
        <source>Play at this speed</source>
        <translation>この速さで再生</translation>
    </message>
    <message>
        <source>Accept and next</source>
        <translation>採用して次へ</translation>
    </message>
    <message>
        <source>Accept the key pose at the cursor and go to the next one to review</source>
        <translation>カーソル位置のキーポーズを採用し、次の未確認のキーポーズへ移動</translation>
    </message>
    <message>
        <source>Reject and next</source>
        <translation>却下して次へ</translation>
    </message>
    <message>
        <source>Reject the key pose at the cursor and go to the next one to review</source>
        <translation>カーソル位置のキーポーズを却下し、次の未確認のキーポーズへ移動</translation>
    </message>
    <message>
        <source>Add key pose</source>
        <translation>キーポーズを追加</translation>
    </message>
    <message>
        <source>Add a key pose at the cursor</source>
        <translation>カーソル位置にキーポーズを追加</translation>
    </message>
    <message>
        <source>Delete key pose</source>
        <translation>キーポーズを削除</translation>
    </message>
    <message>
        <source>Remove the key pose at the cursor</source>
        <translation>カーソル位置のキーポーズを削除</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>元に戻す</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>やり直し</translation>
    </message>
    <message>
        <source>Zoom in</source>
        <translation>拡大</translation>
    </message>
    <message>
        <source>Show less time, in more detail</source>
        <translation>短い時間を詳しく表示</translation>
    </message>
    <message>
        <source>Zoom out</source>
        <translation>縮小</translation>
    </message>
    <message>
        <source>Show more time</source>
        <translation>長い時間を表示</translation>
    </message>
    <message>
        <source>Zoom to fit</source>
        <translation>全体に合わせる</translation>
    </message>
    <message>
        <source>Show the whole performance</source>
        <translation>演技全体を表示</translation>
    </message>
    <message>
        <source>Zoom to selection</source>
        <translation>選択範囲に合わせる</translation>
    </message>
    <message>
        <source>Show the time range selected with Shift+drag</source>
        <translation>Shift+ドラッグで選んだ時間範囲を表示</translation>
    </message>
    <message>
        <source>Scroll left</source>
        <translation>左へ送る</translation>
    </message>
    <message>
        <source>Move the view back by a tenth</source>
        <translation>表示を 1/10 だけ前へ</translation>
    </message>
    <message>
        <source>Scroll right</source>
        <translation>右へ送る</translation>
    </message>
    <message>
        <source>Move the view on by a tenth</source>
        <translation>表示を 1/10 だけ先へ</translation>
    </message>
    <message>
        <source>Logarithmic frequency</source>
        <translation>周波数を対数目盛で</translation>
    </message>
    <message>
        <source>Spectrogram frequency axis: logarithmic or linear</source>
        <translation>スペクトログラムの周波数軸: 対数目盛か線形目盛か</translation>
    </message>
    <message>
        <source>Music earlier by 10 ms</source>
        <translation>音楽を 10 ミリ秒早める</translation>
    </message>
    <message>
        <source>Nudge the offset between music and motion by -10 ms</source>
        <translation>音楽とモーションのずれを -10 ミリ秒動かす</translation>
    </message>
    <message>
        <source>Music later by 10 ms</source>
        <translation>音楽を 10 ミリ秒遅らせる</translation>
    </message>
    <message>
        <source>Nudge the offset between music and motion by +10 ms</source>
        <translation>音楽とモーションのずれを +10 ミリ秒動かす</translation>
    </message>
    <message>
        <source>Add beat</source>
        <translation>拍を追加</translation>
    </message>
    <message>
        <source>Add a beat line at the cursor</source>
        <translation>カーソルの位置に拍の線を追加します</translation>
    </message>
    <message>
        <source>Delete beat</source>
        <translation>拍を削除</translation>
    </message>
    <message>
        <source>Remove the beat line nearest the cursor (within a quarter of a beat)</source>
        <translation>カーソルに最も近い拍の線を削除します(4分の1拍以内)</translation>
    </message>
    <message>
        <source>Go to start</source>
        <translation>先頭へ</translation>
    </message>
    <message>
        <source>Move the cursor to the start</source>
        <translation>カーソルを先頭へ移動</translation>
    </message>
    <message>
        <source>Go to end</source>
        <translation>末尾へ</translation>
    </message>
    <message>
        <source>Move the cursor to the end</source>
        <translation>カーソルを末尾へ移動</translation>
    </message>
    <message>
        <source>Move key pose to previous beat</source>
        <translation>キーポーズを前の拍へ</translation>
    </message>
    <message>
        <source>Move the key pose at the cursor to the beat before it</source>
        <translation>カーソル位置のキーポーズを一つ前の拍へ移動</translation>
    </message>
    <message>
        <source>Move key pose to next beat</source>
        <translation>キーポーズを次の拍へ</translation>
    </message>
    <message>
        <source>Move the key pose at the cursor to the beat after it</source>
        <translation>カーソル位置のキーポーズを一つ後の拍へ移動</translation>
    </message>
    <message>
        <source>Move key pose one frame earlier</source>
        <translation>キーポーズを1フレーム前へ</translation>
    </message>
    <message>
        <source>Move the key pose at the cursor one motion frame back</source>
        <translation>カーソル位置のキーポーズを1フレーム前へ移動</translation>
    </message>
    <message>
        <source>Move key pose one frame later</source>
        <translation>キーポーズを1フレーム後へ</translation>
    </message>
    <message>
        <source>Move the key pose at the cursor one motion frame on</source>
        <translation>カーソル位置のキーポーズを1フレーム後へ移動</translation>
    </message>
</context>
</TS>
