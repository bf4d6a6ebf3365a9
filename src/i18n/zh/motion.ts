import type { Messages } from '../messages';
import { motionIk } from './motion-ik';
import { motionUrl } from './motion-url';

export const motion: Messages['motion'] = {
  toolbar: {
    open: '打开 BVH 文件…',
    openLabel: '打开一个 BVH 动作文件',
    builtIn: '内置动作…',
    builtInLabel: '打开一个内置动作',
    builtIns: { walk: '行走（内置）', wave: '挥手（内置）' },
    drop: '或把 .bvh 文件拖到视图上',
    dropHere: '松开即可打开这个 .bvh 文件',
    body: ' 身体',
    bodyTitle: '在骨骼外画出身体（B）；关节仍在前面，可以点选',
    undo: '撤销',
    redo: '重做',
    undoTitle: (edit) => `撤销：${edit}（Ctrl+Z）`,
    redoTitle: (edit) => `重做：${edit}（Ctrl+Shift+Z）`,
    nothingToUndo: '没有可撤销的操作',
    nothingToRedo: '没有可重做的操作',
    export: '导出 BVH',
    exporting: '正在导出…',
    exportFailed: (message) => `导出失败：${message}`,
    summary: (joints, dofs, frames, fps) => `${joints} 个关节，${dofs} 个自由度，${frames} 帧，${fps} fps`,
  },
  load: {
    parsing: (what) => `正在解析 ${what}…`,
    reading: (what, loaded, total) => `正在读取 ${what}：${loaded} / ${total} MB`,
    opening: (what) => `正在打开 ${what}…`,
    failed: '文件无法打开：',
    stillLoaded: (name) => `“${name}” 仍然保持加载。`,
    dismiss: '关闭',
    toast: (error) => `文件无法打开：${error}`,
  },
  playback: {
    label: '动作播放',
    scrub: '帧',
    loop: ' 循环',
    follow: ' 跟随根关节',
    frame: '帧',
    describe: (frame, last, time) => `第 ${frame} / ${last} 帧 · ${time} s`,
  },
  hierarchy: {
    heading: (joints, dofs) => `层级 · ${joints} 个关节，${dofs} 个自由度`,
    dofs: (n, channels) => `${n} 个自由度：${channels}`,
    more: (n) => `… 还有 ${n} 个关节（在场景中点击一个，就会在上面显示它）。`,
    clickJoint: '点击一个关节（这里或场景中），查看它的 Qᵢ 和 pᵢ。',
    quaternion: 'Qᵢ (x y z w)',
    matrix: 'Qᵢ 的旋转矩阵 R',
  },
  viewKeys:
    '角色的 3D 视图。左右方向键逐帧移动，Home 和 End 跳到首尾，空格键播放。选定末端后，A 和 D 沿 x 移动它的 IK 手柄，' +
    'S 和 W 沿 y，Q 和 E 沿 z（按住 Shift 步子更小）；新的目标位置会被朗读出来。',
  ik: motionIk,
  url: motionUrl,
};
