format: pipetool/scene-1
name: room_0003
cell: 0.1
room: [5.6, 9.2, 3.7]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.7]
- kind: column
  min: [0.0, 8.5, 0.0]
  max: [0.7, 9.2, 3.7]
- kind: column
  min: [0.0, 3.8, 0.0]
  max: [0.7, 4.5, 3.7]
- kind: column
  min: [4.9, 0.0, 0.0]
  max: [5.6, 0.7, 3.7]
- kind: column
  min: [4.9, 8.5, 0.0]
  max: [5.6, 9.2, 3.7]
- kind: column
  min: [4.9, 3.8, 0.0]
  max: [5.6, 4.5, 3.7]
- kind: beam
  min: [0.0, 0.0, 2.9]
  max: [5.6, 0.4, 3.7]
  role: main
- kind: beam
  min: [0.0, 8.8, 2.9]
  max: [5.6, 9.2, 3.7]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.9]
  max: [0.4, 9.2, 3.7]
  role: main
- kind: beam
  min: [5.2, 0.0, 2.9]
  max: [5.6, 9.2, 3.7]
  role: main
- kind: beam
  min: [0.0, 3.9, 2.9]
  max: [5.6, 4.3, 3.7]
  role: main
- kind: beam
  min: [2.5, 0.0, 3.4]
  max: [2.8, 9.2, 3.7]
  role: secondary
pipes:
- id: p1
  start: [0.0, 1.75, 0.75]
  end: [3.45, 9.2, 2.75]
  diameter: 0.1
